#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

struct SimpleScanMatcherOptions {
  // Coarse search window around the given pose and its steps.
  double search_radius_m = 1.0;
  double search_angle_rad = 0.04;
  double coarse_step_m = 0.04;
  double coarse_angle_step_rad = 0.01;
  // Spread of the likelihood field the coarse search scores points in.
  double field_sigma_m = 0.05;
  // How far off the given pose may be (1 sigma); a weak prior that breaks ties between equally
  // good alignments and steadies directions the scene does not constrain.
  double prior_sigma_m = 0.5;
  double prior_sigma_rad = 0.02;
  // Fine step: point-to-line ICP with this correspondence gate and range noise.
  double icp_gate_m = 0.10;
  // Neighbourhood for the surface normals (PCA): the points within normal_radius_m, or the
  // eight nearest within max_normal_radius_m where they are sparser; and the least cosine
  // between the oriented normals of two points that may correspond.
  double normal_radius_m = 0.10;
  double max_normal_radius_m = 0.40;
  double min_normal_cosine = 0.8;
  // Points without a line-like neighbourhood (posts, trunks, corners) are matched point to
  // point when this is set, each moved on along its beam by blob_radius_m first: a post seen
  // from different sides then meets at its centre instead of centimetres apart.
  bool match_blobs = true;
  double blob_radius_m = 0.05;
  double range_noise_m = 0.01;
  int icp_iterations = 20;
  // A match needs this many points within the gate, and this share of the scan's points.
  std::size_t min_matched_points = 30;
  double min_matched_fraction = 0.2;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("search_radius_m", search_radius_m);
    v("search_angle_rad", search_angle_rad);
    v("coarse_step_m", coarse_step_m);
    v("coarse_angle_step_rad", coarse_angle_step_rad);
    v("field_sigma_m", field_sigma_m);
    v("prior_sigma_m", prior_sigma_m);
    v("prior_sigma_rad", prior_sigma_rad);
    v("icp_gate_m", icp_gate_m);
    v("normal_radius_m", normal_radius_m);
    v("max_normal_radius_m", max_normal_radius_m);
    v("min_normal_cosine", min_normal_cosine);
    v("match_blobs", match_blobs);
    v("blob_radius_m", blob_radius_m);
    v("range_noise_m", range_noise_m);
    v("icp_iterations", icp_iterations);
    v("min_matched_points", min_matched_points);
    v("min_matched_fraction", min_matched_fraction);
  }
  void validate() const;
};

// Points on the plane with the position of the sensor that saw each: the matcher orients every
// point's surface normal towards its sensor, so that the two faces of a thin object (a table
// top seen from the north and from the south) are never taken for one another.
struct SensedPoints {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> sensors;  // one per point
};

struct PointScanMatch {
  Pose2 correction;         // applied to the scan's points: correction * p lands on the map
  std::size_t matched = 0;  // points within the gate at the end
  double rms_m = 0.0;       // their point-to-line residual
  bool accepted = false;    // enough points matched; otherwise correction is the identity
  // Information (inverse covariance) of the correction from the matched points alone (no
  // prior), (x, y, theta) about the frame's origin: near zero along directions the scene leaves
  // open, such as along a single wall.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

// A small scan-to-map matcher for 2D point sets (a stand-in until the SLAM matcher lands; kept in
// its own file so that it can be swapped): a correlative search over a window of poses, scoring
// the points in a Gaussian likelihood field of the map points (Olson 2009, "Real-time
// correlative scan matching") with one field per direction of the surface normal, then
// Gauss-Newton point-to-line ICP (Censi 2008, PL-ICP) between points of compatible normals
// (points on lines only with points on lines facing the same way; blobs such as posts only
// with blobs, and only when asked), both
// regularised by a Gaussian prior on the pose change. Points and map are in the same frame; the
// correction is about that frame's origin, so centre them near the scan.
// What is known of the correction before matching: its mean and spread (1 sigma), when known
// better than the options say (e.g. a GPS pose's standard error; a mean other than identity
// when the scan was corrected before and the prior still refers to its first pose).
struct MatchPrior {
  Pose2 mean;
  double sigma_m = 0.5;
  double sigma_rad = 0.02;
};

class SimpleScanMatcher {
 public:
  explicit SimpleScanMatcher(SimpleScanMatcherOptions options = {});

  // The coarse window is the options' or three prior sigmas, whichever is smaller, about the
  // prior's mean. ICP then refines locally: it may move at most 1.5 coarse steps (translation
  // and angle) from the coarse optimum, so that it cannot slide along a direction the scene
  // leaves open.
  PointScanMatch match(const SensedPoints& map, const SensedPoints& scan,
                       const std::optional<MatchPrior>& prior = std::nullopt) const;

 private:
  SimpleScanMatcherOptions options_;
};

}  // namespace laserslam

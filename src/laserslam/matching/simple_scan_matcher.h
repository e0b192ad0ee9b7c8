#pragma once

#include <Eigen/Core>
#include <cstddef>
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
  double range_noise_m = 0.01;
  int icp_iterations = 20;
  // A match needs this many points within the gate, and this share of the scan's points.
  std::size_t min_matched_points = 30;
  double min_matched_fraction = 0.3;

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
    v("range_noise_m", range_noise_m);
    v("icp_iterations", icp_iterations);
    v("min_matched_points", min_matched_points);
    v("min_matched_fraction", min_matched_fraction);
  }
  void validate() const;
};

struct ScanMatch {
  Pose2 correction;         // applied to the scan's points: correction * p lands on the map
  std::size_t matched = 0;  // points within the gate at the end
  double rms_m = 0.0;       // their point-to-line residual
  bool accepted = false;    // enough points matched; otherwise correction is the identity
};

// A small scan-to-map matcher for 2D point sets (a stand-in until the SLAM matcher lands; kept in
// its own file so that it can be swapped): a correlative search over a window of poses, scoring
// the points in a Gaussian likelihood field of the map points (Olson 2009, "Real-time
// correlative scan matching"), then Gauss-Newton point-to-line ICP (Censi 2008, PL-ICP) from the
// best pose, both regularised by a Gaussian prior on the pose change. Points and map are in the
// same frame; the correction is about that frame's origin, so centre them near the scan.
class SimpleScanMatcher {
 public:
  explicit SimpleScanMatcher(SimpleScanMatcherOptions options = {});

  ScanMatch match(const std::vector<Eigen::Vector2d>& map_points,
                  const std::vector<Eigen::Vector2d>& scan_points) const;

 private:
  SimpleScanMatcherOptions options_;
};

}  // namespace laserslam

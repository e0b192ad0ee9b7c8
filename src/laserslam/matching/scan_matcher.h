#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/matching/correlative_search.h"
#include "laserslam/matching/distance_field.h"
#include "laserslam/matching/end_point_residual.h"
#include "laserslam/matching/oriented_points.h"
#include "laserslam/matching/point_to_line_residual.h"
#include "laserslam/matching/pose_refinement.h"
#include "laserslam/matching/search_window.h"

namespace laserslam {

struct ScanMatcherOptions {
  // Point noise. Distance-field maps: the end-point model's σ (Thrun et al., "Probabilistic
  // Robotics", eq. 6.33), a beam end point N(0, σ²) from the nearest obstacle, mixed with a
  // uniform part of relative weight outlier_weight (people, glass, unmapped space); GMapping:
  // sigma (matching) and lsigma. Point maps: the σ of each point-to-line residual.
  double sigma_m = 0.05;
  double outlier_weight = 0.1;
  // The correlative search scores in a kernel this much wider than σ (a wider basin); on
  // distance fields a first refinement runs with it too, then the fine one. 1 disables that
  // coarse pass.
  double coarse_sigma_factor = 3.0;
  int max_iterations = 15;  // per refinement pass (GMapping: iterations)
  // Exhaustive correlative search (Olson 2009) before refinement, over ± window around the
  // initial guess (at most 3 σ of the prior when there is one); 0 disables it (the default
  // with odometry).
  double search_linear_window_m = 0.0;
  double search_angular_window_rad = 0.0;
  // The search's lattice; 0: the distance field's cell (point maps: the search kernel's width)
  // and an angle step that moves a typical point by about one search kernel width.
  double search_linear_step_m = 0.0;
  double search_angular_step_rad = 0.0;
  std::size_t search_max_points = 0;  // the search scores every k-th point to about this; 0: all
  // A direction of the pose is degenerate (a corridor along its axis, a round room in
  // rotation) when its information is below this fraction of the best constrained one.
  double degeneracy_ratio = 0.01;
  // A match needs this many points (distance fields: in the scan; point maps: matched).
  std::size_t min_points = 10;
  // Gaussian prior on the pose about the initial guess (1 σ; 0: none), unless a match is given
  // one: it penalises the search and regularises the refinement.
  double prior_sigma_m = 0.0;
  double prior_sigma_rad = 0.0;
  // > 0: the refinement stays within this many search steps (translation and angle) of the
  // search's optimum, so that it cannot slide along a direction the scene leaves open.
  double refine_reach_steps = 0.0;
  PointToLineOptions point_to_line;  // point maps only

  template <typename Visitor>
  void visit(Visitor& v) {
    v("sigma_m", sigma_m);
    v("outlier_weight", outlier_weight);
    v("coarse_sigma_factor", coarse_sigma_factor);
    v("max_iterations", max_iterations);
    v("search_linear_window_m", search_linear_window_m);
    v("search_angular_window_rad", search_angular_window_rad);
    v("search_linear_step_m", search_linear_step_m);
    v("search_angular_step_rad", search_angular_step_rad);
    v("search_max_points", search_max_points);
    v("degeneracy_ratio", degeneracy_ratio);
    v("min_points", min_points);
    v("prior_sigma_m", prior_sigma_m);
    v("prior_sigma_rad", prior_sigma_rad);
    v("refine_reach_steps", refine_reach_steps);
    v("point_to_line", point_to_line);
  }
  void validate() const;
};

struct ScanMatch {
  bool valid = false;  // false: too few points (matched), the pose is the initial guess
  Pose2 pose;
  // Information (Gauss-Newton Hessian of the data term's negative log-likelihood, no prior) and
  // its inverse at the pose, in (x, y, theta). Degenerate directions have next to no
  // information, so their variance is huge rather than the pose sliding along them.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // The information without its degenerate directions: what the scan really says.
  Eigen::Matrix3d constrained_information = Eigen::Matrix3d::Zero();
  int degenerate_directions = 0;
  double log_likelihood = 0.0;  // minus the data term's cost
  // Distance fields: mean of exp(-d²/2σ²) over points; point maps: share of points matched.
  double score = 0.0;
  std::size_t points = 0;
  std::size_t matched = 0;  // points with a residual (distance fields: all)
  double rms_m = 0.0;       // their RMS residual
  int iterations = 0;
};

// The one scan matcher (Olson 2009; Censi 2008; Hess et al. 2016): an exhaustive correlative
// search over a window (correlative_search.h; branch_and_bound_search.h is the global one), then
// Gauss-Newton refinement with a pluggable residual (pose_refinement.h) and an optional Gaussian
// prior, then the match's information and degeneracy (match_information.h). What the scan is
// matched against chooses the residual:
// - a distance field (the SLAM map): the robust end-point likelihood (end_point_residual.h),
//   coarse then fine, with bilinear interpolation for sub-cell accuracy;
// - another point set (the lawn's stations): point-to-line ICP between points of compatible
//   oriented normals, blobs point to point (point_to_line_residual.h), searched in one
//   likelihood field per normal direction (normal_likelihood_fields.h).
// Steps are restricted to the well-constrained directions (Zhang et al. 2016), so a featureless
// corridor leaves the pose where the prior put it along the corridor and reports the direction
// in the covariance.
class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options = {});
  const ScanMatcherOptions& options() const { return options_; }

  // Scan points (base frame) against a distance field: searches the options' window around
  // `initial`, then refines.
  ScanMatch match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& initial) const;
  // The same with another search window (a window of zero: refinement alone).
  ScanMatch match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& initial, const SearchWindow& window) const;
  // The best pose of the correlative search window (the initial guess when it is empty).
  Pose2 search(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
               const Pose2& initial, const SearchWindow& window) const;
  // Points against points (same frame): the pose that, applied to the scan's points, lands them
  // on the map's; the search is about the prior's mean (identity without one). The prior is the
  // given one, else the options'. Centre both sets near the scan: the pose turns about the
  // frame's origin.
  ScanMatch match(const SensedPoints& map, const SensedPoints& scan,
                  const std::optional<PosePrior>& prior = std::nullopt) const;

  SearchWindow window() const {
    return {options_.search_linear_window_m, options_.search_angular_window_rad};
  }
  // Sum over points of log(exp(-d²/2σ²) + outlier_weight) at `pose`.
  double log_likelihood(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& pose) const;

 private:
  std::optional<PosePrior> prior_at(const Pose2& initial,
                                    const std::optional<PosePrior>& given) const;
  SearchLattice lattice(const SearchWindow& window, double cell_m, double lever_m) const;
  PoseRefinementOptions refinement(const std::optional<PosePrior>& prior,
                                   const Eigen::Vector3d& start, const SearchLattice& lattice,
                                   double tolerance_m) const;
  Pose2 search_field(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                     const Pose2& initial, const SearchLattice& lattice,
                     const std::optional<PosePrior>& prior) const;
  Pose2 search_points(const OrientedPoints& map, const OrientedPoints& scan, const Pose2& initial,
                      const SearchLattice& lattice, const std::optional<PosePrior>& prior) const;
  // The final linearisation at the refined pose (degenerate motion taken back) as a match.
  ScanMatch assess(const LinearizeAt& linearize, const Eigen::Vector3d& start,
                   const RefinedPose& refined, double lever_m,
                   const std::optional<PosePrior>& prior) const;

  ScanMatcherOptions options_;
  EndPointKernel fine_;
  EndPointKernel coarse_;
};

}  // namespace laserslam

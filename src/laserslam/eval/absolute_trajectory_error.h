#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "laserslam/eval/error_statistics.h"
#include "laserslam/eval/pose_lookup.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

struct AbsoluteTrajectoryErrorOptions {
  PoseLookupOptions lookup;
  // Off: reference poses with no estimated pose at their stamp are skipped and counted
  // (ate_unmatched_poses); estimators often put out fewer poses than the reference holds.
  // On: such a pose is an error naming the reference file.
  bool require_all = false;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("lookup", lookup);
    v("require_all", require_all);
  }
  void validate() const;
};

struct AbsolutePoseError {
  double timestamp_s = 0.0;
  double translation_m = 0.0;
  double rotation_rad = 0.0;  // absolute heading error after alignment, in [0, pi]
};

struct AbsoluteTrajectoryErrorReport {
  // Maps the estimate's frame onto the reference's: reference ≈ alignment ⊕ estimate.
  Pose2 alignment;
  std::vector<AbsolutePoseError> errors;  // in the reference's time order
  Trajectory aligned_estimate;            // matched estimated poses, aligned
  std::size_t unmatched = 0;
  ErrorStatistics translation_m;
  ErrorStatistics rotation_deg;

  // ate_rmse_m, ate_mean_m, ate_median_m, ate_std_m, ate_max_m, ate_rotation_{rmse,mean,max}_deg,
  // ate_matched_poses, ate_unmatched_poses, ate_alignment_{x_m,y_m,theta_deg}.
  Metrics metrics() const;
};

// Absolute trajectory error (Sturm et al. 2012) after the least-squares SE(2) alignment of the
// estimated positions onto the reference positions, matched by timestamp. Throws InputError
// naming `reference_name` when fewer than two poses match (or one is missing and require_all).
AbsoluteTrajectoryErrorReport evaluate_absolute_trajectory_error(
    const PoseIndex& estimate, const Trajectory& reference,
    const AbsoluteTrajectoryErrorOptions& options, const std::string& estimate_name,
    const std::string& reference_name);

}  // namespace laserslam

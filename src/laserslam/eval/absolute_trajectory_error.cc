#include "laserslam/eval/absolute_trajectory_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/eval/rigid_alignment.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void AbsoluteTrajectoryErrorOptions::validate() const { validate_nested(lookup, "lookup"); }

AbsoluteTrajectoryErrorReport evaluate_absolute_trajectory_error(
    const PoseIndex& estimate, const Trajectory& reference,
    const AbsoluteTrajectoryErrorOptions& options, const std::string& estimate_name,
    const std::string& reference_name) {
  options.validate();
  Trajectory sorted_reference = reference;
  std::stable_sort(
      sorted_reference.begin(), sorted_reference.end(),
      [](const StampedPose2& a, const StampedPose2& b) { return a.timestamp_s < b.timestamp_s; });
  AbsoluteTrajectoryErrorReport report;
  std::vector<StampedPose2> matched_reference;
  std::vector<Eigen::Vector2d> estimate_points;
  std::vector<Eigen::Vector2d> reference_points;
  for (const StampedPose2& stamped : sorted_reference) {
    const PoseLookup lookup = estimate.find(stamped.timestamp_s, options.lookup);
    if (!lookup.pose) {
      if (options.require_all) {
        char text[160];
        std::snprintf(text, sizeof(text), "reference pose at %.6f s has no pose in ",
                      stamped.timestamp_s);
        throw InputError(reference_name, 0, "timestamp", text + estimate_name);
      }
      ++report.unmatched;
      continue;
    }
    matched_reference.push_back(stamped);
    report.aligned_estimate.push_back({stamped.timestamp_s, *lookup.pose});
    estimate_points.push_back(lookup.pose->translation());
    reference_points.push_back(stamped.pose.translation());
  }
  const auto alignment = align_rigid_2d(estimate_points, reference_points);
  if (!alignment) {
    throw InputError(reference_name, 0, "",
                     std::to_string(matched_reference.size()) + " of its " +
                         std::to_string(reference.size()) + " poses have a pose in " +
                         estimate_name + "; at least 2 are needed");
  }
  report.alignment = *alignment;
  std::vector<double> translation;
  std::vector<double> rotation;
  for (std::size_t i = 0; i < matched_reference.size(); ++i) {
    StampedPose2& aligned = report.aligned_estimate[i];
    aligned.pose = report.alignment * aligned.pose;
    AbsolutePoseError error;
    error.timestamp_s = aligned.timestamp_s;
    error.translation_m =
        (aligned.pose.translation() - matched_reference[i].pose.translation()).norm();
    error.rotation_rad =
        std::abs(normalize_angle(aligned.pose.theta() - matched_reference[i].pose.theta()));
    translation.push_back(error.translation_m);
    rotation.push_back(rad_to_deg(error.rotation_rad));
    report.errors.push_back(error);
  }
  report.translation_m = compute_statistics(std::move(translation));
  report.rotation_deg = compute_statistics(std::move(rotation));
  return report;
}

Metrics AbsoluteTrajectoryErrorReport::metrics() const {
  Metrics metrics;
  metrics.set("ate_matched_poses", errors.size());
  metrics.set("ate_unmatched_poses", unmatched);
  metrics.set("ate_rmse_m", translation_m.rmse);
  metrics.set("ate_mean_m", translation_m.mean);
  metrics.set("ate_median_m", translation_m.median);
  metrics.set("ate_std_m", translation_m.standard_deviation);
  metrics.set("ate_max_m", translation_m.max);
  metrics.set("ate_rotation_rmse_deg", rotation_deg.rmse);
  metrics.set("ate_rotation_mean_deg", rotation_deg.mean);
  metrics.set("ate_rotation_max_deg", rotation_deg.max);
  metrics.set("ate_alignment_x_m", alignment.x());
  metrics.set("ate_alignment_y_m", alignment.y());
  metrics.set("ate_alignment_theta_deg", rad_to_deg(alignment.theta()));
  return metrics;
}

}  // namespace laserslam

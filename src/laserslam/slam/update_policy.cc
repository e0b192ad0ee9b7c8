#include "laserslam/slam/update_policy.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void UpdatePolicyOptions::validate() const {
  require_non_negative(linear_update_m, "linear_update_m");
  require_non_negative(angular_update_rad, "angular_update_rad");
  require(linear_update_m > 0.0 || angular_update_rad > 0.0 || temporal_update_s > 0.0 ||
              every_nth_scan > 0,
          "linear_update_m",
          "no update criterion enabled (set a linear, angular, temporal or "
          "every_nth_scan criterion)");
}

UpdatePolicy::UpdatePolicy(const UpdatePolicyOptions& options) : options_(options) {
  options_.validate();
}

bool UpdatePolicy::should_update(const Pose2& motion, double timestamp_s) {
  if (first_) {
    first_ = false;
    previous_timestamp_s_ = timestamp_s;
    return true;
  }
  linear_m_ += motion.translation().norm();
  angular_rad_ += std::abs(motion.theta());
  const double step_s = timestamp_s - previous_timestamp_s_;
  if (step_s > 0.0) elapsed_s_ += step_s;
  previous_timestamp_s_ = timestamp_s;
  ++scans_;
  const bool update =
      (options_.linear_update_m > 0.0 && linear_m_ >= options_.linear_update_m) ||
      (options_.angular_update_rad > 0.0 && angular_rad_ >= options_.angular_update_rad) ||
      (options_.temporal_update_s > 0.0 && elapsed_s_ >= options_.temporal_update_s) ||
      (options_.every_nth_scan > 0 && scans_ >= options_.every_nth_scan);
  if (update) {
    linear_m_ = 0.0;
    angular_rad_ = 0.0;
    elapsed_s_ = 0.0;
    scans_ = 0;
  }
  return update;
}

}  // namespace laserslam

#include "laserslam/sim/scenario_options.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void LawnOptions::validate() const {
  for (const auto& [value, key] :
       {std::pair{table_x_m, "table_x_m"}, std::pair{table_y_m, "table_y_m"},
        std::pair{table_yaw_deg, "table_yaw_deg"}, std::pair{flower_bed_x_m, "flower_bed_x_m"},
        std::pair{flower_bed_y_m, "flower_bed_y_m"},
        std::pair{flower_bed_yaw_deg, "flower_bed_yaw_deg"}}) {
    require(std::isfinite(value), key, "must be finite");
  }
  require_in_range(table_height_m, 0.2, 1.5, "table_height_m");
}

void ScenarioOptions::validate() const {
  require(std::isfinite(start_time_s) && start_time_s >= 0.0, "start_time_s", "must be >= 0");
  if (platform == Platform::kWalker) require_positive(ceiling_height_m, "ceiling_height_m");
  validate_nested(map, "map");
  validate_nested(ray_caster, "ray_caster");
  validate_nested(laser, "laser");
  validate_nested(laser_mount, "laser_mount");
  if (platform != Platform::kRobot) {
    validate_nested(imu, "imu");
    validate_nested(imu_mount, "imu_mount");
  }
  if (platform == Platform::kMower) {
    validate_nested(gps, "gps");
    validate_nested(gps_mount, "gps_mount");
    validate_nested(mower, "mower");
    validate_nested(lawn, "lawn");
  }
  if (platform == Platform::kWalker) validate_nested(walker, "walker");
  if (platform == Platform::kRobot) {
    validate_nested(odometry, "odometry");
    validate_nested(drive, "drive");
    require(log_pose != LogPose::kOdometry || odometry.enabled, "log_pose",
            "odometry poses need odometry.enabled");
  } else {
    require(log_pose != LogPose::kOdometry, "log_pose", "this platform has no wheel odometry");
  }
}

}  // namespace laserslam

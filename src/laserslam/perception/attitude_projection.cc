#include "laserslam/perception/attitude_projection.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void AttitudeProjectionOptions::validate() const {
  require_positive(laser_height_m, "laser_height_m");
  require_non_negative(floor_margin_m, "floor_margin_m");
  require_non_negative(ceiling_height_m, "ceiling_height_m");
  require_non_negative(ceiling_margin_m, "ceiling_margin_m");
  require(ceiling_height_m == 0.0 || ceiling_height_m - ceiling_margin_m > laser_height_m,
          "ceiling_height_m", "must be above laser_height_m + ceiling_margin_m (or 0: no ceiling)");
  require(floor_margin_m < laser_height_m, "floor_margin_m", "must be below laser_height_m");
}

AttitudeProjector::AttitudeProjector(const AttitudeProjectionOptions& options)
    : options_((options.validate(), options)),
      mounting_(
          Attitude{options.mounting_roll_rad, options.mounting_pitch_rad, options.mounting_yaw_rad}
              .matrix()) {}

ProjectedScan AttitudeProjector::project(const LaserScan& scan,
                                         const Attitude& imu_attitude) const {
  // Level frame: roll and pitch only; yaw stays with the pose estimate.
  const Eigen::Matrix3d level =
      Attitude{imu_attitude.roll_rad, imu_attitude.pitch_rad, 0.0}.matrix() * mounting_;
  ProjectedScan result;
  LaserScan& out = result.scan;
  out = scan;
  out.ranges_m.clear();
  out.intensities.clear();
  out.beam_angles_rad.clear();
  const bool has_intensities = scan.intensities.size() == scan.size();
  const double floor_z = -options_.laser_height_m + options_.floor_margin_m;
  const double ceiling_z =
      options_.ceiling_height_m > 0.0
          ? options_.ceiling_height_m - options_.laser_height_m - options_.ceiling_margin_m
          : INFINITY;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = scan.angle(i);
    const Eigen::Vector3d direction = level * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const double horizontal = std::hypot(direction.x(), direction.y());
    if (horizontal < 1e-6) continue;  // pointing straight up or down: no horizontal content
    float range = scan.ranges_m[i];
    if (scan.is_hit(i)) {
      const double z = range * direction.z();
      if (z < floor_z) {
        ++result.counts.floor;
        continue;
      }
      if (z > ceiling_z) {
        ++result.counts.ceiling;
        continue;
      }
      range = static_cast<float>(range * horizontal);
    }
    ++result.counts.kept;
    out.ranges_m.push_back(range);
    out.beam_angles_rad.push_back(std::atan2(direction.y(), direction.x()));
    if (has_intensities) out.intensities.push_back(scan.intensities[i]);
  }
  return result;
}

}  // namespace laserslam

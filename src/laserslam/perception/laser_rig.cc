#include "laserslam/perception/laser_rig.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

void require_vector3(const std::vector<double>& values, std::string_view key) {
  require(values.size() == 3, key, "expected 3 numbers [x, y, z]");
  for (const double value : values) require(std::isfinite(value), key, "must be finite");
}

}  // namespace

void LaserRigOptions::validate() const {
  require_vector3(gimbal_position_m, "gimbal_position_m");
  require_vector3(laser_offset_m, "laser_offset_m");
  require_in_range(min_tilt_rad, -1.5, 1.5, "min_tilt_rad");
  require_in_range(max_tilt_rad, -1.5, 1.5, "max_tilt_rad");
  require(min_tilt_rad <= max_tilt_rad, "max_tilt_rad", "must be >= min_tilt_rad");
}

Eigen::Vector3d LaserRigOptions::gimbal_position() const {
  return {gimbal_position_m[0], gimbal_position_m[1], gimbal_position_m[2]};
}

Eigen::Vector3d LaserRigOptions::laser_offset() const {
  return {laser_offset_m[0], laser_offset_m[1], laser_offset_m[2]};
}

Eigen::Isometry3d map_from_body(const Eigen::Vector3d& position_m, const Attitude& attitude) {
  return make_transform(position_m, attitude);
}

Eigen::Isometry3d map_from_body(const Eigen::Vector3d& position_m,
                                const Eigen::Quaterniond& orientation) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = orientation.normalized().toRotationMatrix();
  transform.translation() = position_m;
  return transform;
}

Eigen::Isometry3d body_from_gimbal(const LaserRigOptions& rig) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() = rig.gimbal_position();
  return transform;
}

Eigen::Isometry3d gimbal_from_laser(const LaserRigOptions& rig, double tilt_rad) {
  // Ry(+tilt) turns the laser's x axis to (cos t, 0, -sin t): positive tilt looks down.
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  transform.translation() = transform.linear() * rig.laser_offset();
  return transform;
}

Eigen::Isometry3d map_from_laser(const Eigen::Isometry3d& map_from_body_transform,
                                 const LaserRigOptions& rig, double tilt_rad) {
  return map_from_body_transform * body_from_gimbal(rig) * gimbal_from_laser(rig, tilt_rad);
}

}  // namespace laserslam

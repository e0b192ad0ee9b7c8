#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "laserslam/geometry/attitude.h"

namespace laserslam {

// Where a laser on a tilting gimbal sits on the platform. Frames (all x forward, y left, z up):
// body (the platform, origin on the ground below its reference point), gimbal (turns about its
// y axis), laser (the scan plane is its x-y plane).
struct LaserRigOptions {
  // Gimbal pivot in the body frame (m): forward, left, up.
  std::vector<double> gimbal_position_m = {0.0, 0.0, 0.5};
  // Lever arm from the pivot to the laser origin (m), in the tilting frame: it turns with the
  // gimbal (at tilt 0 it is the offset in the body's axes).
  std::vector<double> laser_offset_m = {0.0, 0.0, 0.0};
  // Accepted gimbal tilts (rad); positive pitches the beams down. A tilt outside is an error.
  double min_tilt_rad = -0.1;
  double max_tilt_rad = 0.8;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("gimbal_position_m", gimbal_position_m);
    v("laser_offset_m", laser_offset_m);
    v("min_tilt_rad", min_tilt_rad);
    v("max_tilt_rad", max_tilt_rad);
  }
  void validate() const;

  Eigen::Vector3d gimbal_position() const;
  Eigen::Vector3d laser_offset() const;
};

// The homogeneous transforms (4x4, as Eigen::Isometry3d) of one scan point's chain:
//   map ← laser = (map ← body) · (body ← gimbal) · (gimbal ← laser)
// map ← body: position p from GPS and attitude M = Rz(yaw)·Ry(pitch)·Rx(roll) from the IMU;
// body ← gimbal: translation to the pivot; gimbal ← laser: Ry(tilt) then the lever arm.
// A laser point (r cos a, r sin a, 0, 1) maps to the map frame by the product.
Eigen::Isometry3d map_from_body(const Eigen::Vector3d& position_m, const Attitude& attitude);
Eigen::Isometry3d map_from_body(const Eigen::Vector3d& position_m,
                                const Eigen::Quaterniond& orientation);
Eigen::Isometry3d body_from_gimbal(const LaserRigOptions& rig);
Eigen::Isometry3d gimbal_from_laser(const LaserRigOptions& rig, double tilt_rad);
Eigen::Isometry3d map_from_laser(const Eigen::Isometry3d& map_from_body_transform,
                                 const LaserRigOptions& rig, double tilt_rad);

}  // namespace laserslam

#pragma once

#include <Eigen/Geometry>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// Where a sensor sits on its platform: translation and roll/pitch/yaw (M = Rz·Ry·Rx) of the
// sensor frame in the platform (base) frame. Degrees, because people measure mounts in degrees.
struct Mount {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("x_m", x_m);
    v("y_m", y_m);
    v("z_m", z_m);
    v("roll_deg", roll_deg);
    v("pitch_deg", pitch_deg);
    v("yaw_deg", yaw_deg);
  }
  void validate() const;

  Eigen::Isometry3d transform() const;  // base -> sensor
  Pose2 planar() const;                 // (x, y, yaw): base -> sensor in the plane
};

// The planar pose (x, y, yaw) of a 3D pose, yaw from M = Rz(yaw)·Ry(pitch)·Rx(roll).
Pose2 planar_pose(const Eigen::Isometry3d& pose);

}  // namespace laserslam

#pragma once

#include <cstddef>

#include "laserslam/geometry/attitude.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// Helmet preprocessing: a scan taken by a tilted laser becomes a horizontal 2D scan.
struct AttitudeProjectionOptions {
  // Height of the laser above the floor (helmet: the wearer's head). Beams whose 3D end point
  // lies within `floor_margin_m` of the floor are floor hits and are dropped.
  double laser_height_m = 1.70;
  double floor_margin_m = 0.15;
  // Ceiling height above the floor; 0 means "no ceiling" (outdoors). End points within
  // `ceiling_margin_m` below it are ceiling hits and are dropped.
  double ceiling_height_m = 2.60;
  double ceiling_margin_m = 0.15;
  // Mounting of the laser relative to the IMU (sensor-to-helmet offset), rad.
  double mounting_roll_rad = 0.0;
  double mounting_pitch_rad = 0.0;
  double mounting_yaw_rad = 0.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("laser_height_m", laser_height_m);
    v("floor_margin_m", floor_margin_m);
    v("ceiling_height_m", ceiling_height_m);
    v("ceiling_margin_m", ceiling_margin_m);
    v("mounting_roll_rad", mounting_roll_rad);
    v("mounting_pitch_rad", mounting_pitch_rad);
    v("mounting_yaw_rad", mounting_yaw_rad);
  }
  void validate() const;
};

struct ProjectionCounts {
  std::size_t kept = 0;
  std::size_t floor = 0;
  std::size_t ceiling = 0;
};

struct ProjectedScan {
  LaserScan scan;  // horizontal, irregular beam angles (LaserScan::beam_angles_rad)
  ProjectionCounts counts;
};

// Rotates every beam by the IMU attitude M = Rz(yaw)·Ry(pitch)·Rx(roll) (times the mounting
// rotation) and projects it onto the horizontal plane. Yaw is kept out of the projection: the
// result is in the level frame that shares the laser's heading, so the estimator still owns the
// heading. A hit's projected range is its horizontal distance; floor and ceiling hits are
// dropped (they say nothing about walls); no-returns keep their projected direction.
class AttitudeProjector {
 public:
  explicit AttitudeProjector(const AttitudeProjectionOptions& options);

  ProjectedScan project(const LaserScan& scan, const Attitude& imu_attitude) const;

 private:
  AttitudeProjectionOptions options_;
  Eigen::Matrix3d mounting_;
};

}  // namespace laserslam

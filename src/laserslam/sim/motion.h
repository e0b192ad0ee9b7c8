#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "laserslam/geometry/trajectory.h"

namespace laserslam {

// The continuous-time motion of a platform: its base frame in the world (x east/forward, y
// north/left, z up) at any time. Sensors sample it through their mounts, so the laser's 6-DoF
// pose used for ray casting and the IMU's attitude and specific force all come from one and
// the same trajectory. Outside [start, end] the pose holds its end values.
class Motion {
 public:
  virtual ~Motion() = default;
  virtual double start_time_s() const = 0;
  virtual double end_time_s() const = 0;
  virtual Eigen::Isometry3d base_pose(double timestamp_s) const = 0;
  // Tilt of the laser gimbal (rotation about the laser's y axis, positive pitches the beams
  // down); 0 for platforms without one.
  virtual double gimbal_tilt_rad(double /*timestamp_s*/) const { return 0.0; }
};

// Pose and derivatives of a frame rigidly attached to a moving platform.
struct Kinematics {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();            // frame -> world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();            // world frame
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();       // world frame
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  // in the frame itself
};

// Central differences over ±step_s (error O(step²)): the kinematics of base · mount at time t.
Kinematics frame_kinematics(const Motion& motion, const Eigen::Isometry3d& mount,
                            double timestamp_s, double step_s = 1e-3);

// A planar trajectory sampled densely (e.g. a simulated robot at 100 Hz), linearly interpolated
// between samples, at constant height 0 and level.
class SampledMotion : public Motion {
 public:
  explicit SampledMotion(Trajectory samples);
  double start_time_s() const override { return samples_.front().timestamp_s; }
  double end_time_s() const override { return samples_.back().timestamp_s; }
  Eigen::Isometry3d base_pose(double timestamp_s) const override;
  Pose2 planar_pose(double timestamp_s) const;
  const Trajectory& samples() const { return samples_; }

 private:
  Trajectory samples_;
};

Eigen::Isometry3d to_isometry(const Pose2& pose, double z_m = 0.0);

// C1 "smoothstep" 3u² - 2u³ on [0, 1] (clamped): zero slope at both ends.
double smoothstep(double u);

}  // namespace laserslam

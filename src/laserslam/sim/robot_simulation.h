#pragma once

#include <memory>
#include <optional>
#include <string>

#include "laserslam/common/random.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/sim/collision.h"
#include "laserslam/sim/differential_drive.h"
#include "laserslam/sim/laser_model.h"
#include "laserslam/sim/mount.h"
#include "laserslam/sim/odometry_model.h"
#include "laserslam/sim/ray_caster.h"

namespace laserslam {

struct RobotSimulationOptions {
  LaserModelOptions laser = sick_lms100();  // one scan per control cycle: 1 / scan_rate_hz
  Mount laser_mount;
  OdometryModelOptions odometry;
  DriveOptions drive;
  std::uint64_t seed = 1;
  void validate() const;
};

// What the platform reports after each control cycle.
struct RobotStep {
  double timestamp_s = 0.0;
  LaserScan scan;             // at the end of the cycle, odometry_pose and laser_offset filled in
  Odometry odometry;          // at the same time
  TruePose truth;             // exact pose (and the odometry pose)
  bool collided = false;      // the platform touched an object during this cycle and stopped
  std::string collided_with;  // the object's name
};

// The wheelchair's simulated platform in a closed loop: navigation computes a velocity command
// each control cycle, step() advances the unicycle (within its speed, turn-rate and
// acceleration limits) for one cycle, stops it at the last free pose if its footprint would
// touch an object, and returns the new scan, the odometry and the exact truth. It is a plant,
// nothing more: it never sees the estimator.
class RobotSimulation {
 public:
  RobotSimulation(std::shared_ptr<const RayCaster> world, const RobotSimulationOptions& options,
                  const Pose2& start_pose, double start_time_s = 0.0);

  // The reading at the current time without moving (the first cycle's input).
  RobotStep observe();
  RobotStep step(double speed_command_mps, double turn_rate_command_radps);

  double time_s() const { return time_s_; }
  double control_period_s() const { return 1.0 / options_.laser.scan_rate_hz; }
  const Pose2& true_pose() const { return drive_.pose(); }
  double speed_mps() const { return drive_.speed_mps(); }
  double turn_rate_radps() const { return drive_.turn_rate_radps(); }
  const RayCaster& world() const { return *world_; }
  const FootprintCollision& collision() const { return collision_; }
  std::size_t collisions() const { return collisions_; }
  double path_length_m() const { return path_length_m_; }

 private:
  RobotStep reading(bool collided, const std::string& with);

  std::shared_ptr<const RayCaster> world_;
  RobotSimulationOptions options_;
  LaserSimulator laser_;
  Rng laser_rng_;
  OdometrySimulator odometry_;
  DifferentialDrive drive_;
  FootprintCollision collision_;
  double start_time_s_;
  double time_s_;
  std::size_t cycles_ = 0;
  std::size_t collisions_ = 0;
  double path_length_m_ = 0.0;
};

}  // namespace laserslam

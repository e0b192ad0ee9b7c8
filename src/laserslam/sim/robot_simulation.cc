#include "laserslam/sim/robot_simulation.h"

#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/sim/motion.h"
#include "laserslam/sim/simulation.h"

namespace laserslam {

void RobotSimulationOptions::validate() const {
  validate_nested(laser, "laser");
  validate_nested(laser_mount, "laser_mount");
  validate_nested(odometry, "odometry");
  validate_nested(drive, "drive");
}

RobotSimulation::RobotSimulation(std::shared_ptr<const RayCaster> world,
                                 const RobotSimulationOptions& options, const Pose2& start_pose,
                                 double start_time_s)
    : world_(std::move(world)),
      options_(options),
      laser_(options.laser),
      laser_rng_(make_rng(options.seed, kLaserStream)),
      odometry_(options.odometry, make_rng(options.seed, kOdometryStream), start_pose),
      drive_(options.drive, start_pose),
      collision_(world_->world(), options.drive.ground_clearance_m, options.drive.body_height_m),
      start_time_s_(start_time_s),
      time_s_(start_time_s) {
  options_.validate();
  if (const auto object = collision_.collides(start_pose.translation(), options_.drive.radius_m)) {
    throw ConfigError("start_pose",
                      "the start pose overlaps " + world_->world().object_name(*object));
  }
}

RobotStep RobotSimulation::reading(bool collided, const std::string& with) {
  RobotStep step;
  step.timestamp_s = time_s_;
  step.collided = collided;
  step.collided_with = with;
  step.odometry = odometry_.update(time_s_, drive_.pose());
  step.truth = {time_s_, drive_.pose(), step.odometry.pose};
  const Eigen::Isometry3d laser_pose =
      to_isometry(drive_.pose()) * options_.laser_mount.transform();
  step.scan = laser_.scan(*world_, laser_pose, time_s_, &laser_rng_);
  step.scan.laser_offset = options_.laser_mount.planar();
  step.scan.odometry_pose = step.odometry.pose;
  step.scan.laser_pose = step.odometry.pose * step.scan.laser_offset;
  return step;
}

RobotStep RobotSimulation::observe() { return reading(false, ""); }

RobotStep RobotSimulation::step(double speed_command_mps, double turn_rate_command_radps) {
  const double period = control_period_s();
  const double dt = options_.drive.integration_step_s;
  const int substeps = std::max(1, static_cast<int>(std::lround(period / dt)));
  bool collided = false;
  std::string with;
  for (int i = 0; i < substeps && !collided; ++i) {
    const Pose2 before = drive_.pose();
    drive_.step(speed_command_mps, turn_rate_command_radps, period / substeps);
    if (const auto object =
            collision_.collides(drive_.pose().translation(), options_.drive.radius_m)) {
      drive_.set_pose(before);
      drive_.stop();
      collided = true;
      with = world_->world().object_name(*object);
      ++collisions_;
    } else {
      path_length_m_ += (drive_.pose().translation() - before.translation()).norm();
    }
  }
  // Counted, not summed, so that the clock does not drift over a long run.
  ++cycles_;
  time_s_ = start_time_s_ + static_cast<double>(cycles_) * period;
  return reading(collided, with);
}

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/geometry/trajectory.h"

namespace laserslam {

// A differential-drive platform (the wheelchair): unicycle kinematics with speed, turn-rate and
// acceleration limits, a circular footprint for collision checks, and the gains of the simple
// path follower that drives scripted routes.
struct DriveOptions {
  double max_speed_mps = 1.2;
  double max_reverse_speed_mps = 0.3;
  double max_turn_rate_deg_s = 60.0;
  double max_acceleration_mps2 = 0.6;
  double max_turn_acceleration_deg_s2 = 120.0;
  double radius_m = 0.45;      // footprint (collisions)
  double body_height_m = 1.3;  // objects below ground_clearance_m or above this are passed
  double ground_clearance_m = 0.05;
  double integration_step_s = 0.01;
  // Scripted routes: pure pursuit at cruise speed, slowing for turns.
  double cruise_speed_mps = 0.8;
  double lookahead_m = 1.2;
  double goal_tolerance_m = 0.15;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("max_speed_mps", max_speed_mps);
    v("max_reverse_speed_mps", max_reverse_speed_mps);
    v("max_turn_rate_deg_s", max_turn_rate_deg_s);
    v("max_acceleration_mps2", max_acceleration_mps2);
    v("max_turn_acceleration_deg_s2", max_turn_acceleration_deg_s2);
    v("radius_m", radius_m);
    v("body_height_m", body_height_m);
    v("ground_clearance_m", ground_clearance_m);
    v("integration_step_s", integration_step_s);
    v("cruise_speed_mps", cruise_speed_mps);
    v("lookahead_m", lookahead_m);
    v("goal_tolerance_m", goal_tolerance_m);
  }
  void validate() const;
};

// Unicycle state driven by velocity commands. Commands beyond the limits are clipped; the
// actual velocities follow the commands within the acceleration limits.
class DifferentialDrive {
 public:
  DifferentialDrive(const DriveOptions& options, const Pose2& start);

  // One integration step of `dt_s` towards the commanded (v, ω); exact arcs at constant (v, ω).
  void step(double speed_command_mps, double turn_rate_command_radps, double dt_s);

  const Pose2& pose() const { return pose_; }
  double speed_mps() const { return speed_; }
  double turn_rate_radps() const { return turn_rate_; }
  void set_pose(const Pose2& pose) { pose_ = pose; }
  void stop() { speed_ = turn_rate_ = 0.0; }
  const DriveOptions& options() const { return options_; }

 private:
  DriveOptions options_;
  Pose2 pose_;
  double speed_ = 0.0;
  double turn_rate_ = 0.0;
};

// Drives the route (waypoints, in order) with a pure-pursuit follower from rest to rest and
// returns the true trajectory sampled every integration step. Throws ConfigError when the
// route cannot be completed within a generous time limit.
Trajectory drive_route(const std::vector<Eigen::Vector2d>& waypoints, const DriveOptions& options,
                       double start_time_s = 0.0, double start_pause_s = 1.0);

}  // namespace laserslam

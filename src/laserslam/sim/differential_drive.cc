#include "laserslam/sim/differential_drive.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

// Closest point of segment a-b to p, as the fraction along it.
double project(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  return length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
}

}  // namespace

void DriveOptions::validate() const {
  require_positive(max_speed_mps, "max_speed_mps");
  require_non_negative(max_reverse_speed_mps, "max_reverse_speed_mps");
  require_positive(max_turn_rate_deg_s, "max_turn_rate_deg_s");
  require_positive(max_acceleration_mps2, "max_acceleration_mps2");
  require_positive(max_turn_acceleration_deg_s2, "max_turn_acceleration_deg_s2");
  require_positive(radius_m, "radius_m");
  require(body_height_m > ground_clearance_m, "body_height_m", "must be above ground_clearance_m");
  require_non_negative(ground_clearance_m, "ground_clearance_m");
  require_in_range(integration_step_s, 1e-4, 0.1, "integration_step_s");
  require(cruise_speed_mps > 0.0 && cruise_speed_mps <= max_speed_mps, "cruise_speed_mps",
          "must be in (0, max_speed_mps]");
  require_positive(lookahead_m, "lookahead_m");
  require_positive(goal_tolerance_m, "goal_tolerance_m");
}

DifferentialDrive::DifferentialDrive(const DriveOptions& options, const Pose2& start)
    : options_(options), pose_(start) {
  options_.validate();
}

void DifferentialDrive::step(double v_command, double w_command, double dt) {
  const double max_w = deg_to_rad(options_.max_turn_rate_deg_s);
  const double v_target =
      std::clamp(v_command, -options_.max_reverse_speed_mps, options_.max_speed_mps);
  const double w_target = std::clamp(w_command, -max_w, max_w);
  speed_ = approach(speed_, v_target, options_.max_acceleration_mps2 * dt);
  turn_rate_ =
      approach(turn_rate_, w_target, deg_to_rad(options_.max_turn_acceleration_deg_s2) * dt);
  // Exact motion along an arc of constant (v, ω) over dt.
  const double dtheta = turn_rate_ * dt;
  double dx = speed_ * dt;
  double dy = 0.0;
  if (std::abs(dtheta) > 1e-12) {
    const double radius = speed_ / turn_rate_;
    dx = radius * std::sin(dtheta);
    dy = radius * (1.0 - std::cos(dtheta));
  }
  pose_ = pose_ * Pose2(dx, dy, dtheta);
}

namespace {

Eigen::Vector2d closest_on(const std::vector<Eigen::Vector2d>& route, std::size_t segment,
                           const Eigen::Vector2d& p) {
  const double u = project(route[segment], route[segment + 1], p);
  return route[segment] + u * (route[segment + 1] - route[segment]);
}

// The segment nearest to p from `segment` on: it advances while the next one is as close
// (progress along the route never goes back).
std::size_t current_segment(const std::vector<Eigen::Vector2d>& route, std::size_t segment,
                            const Eigen::Vector2d& p) {
  while (segment + 2 < route.size()) {
    const double u = project(route[segment], route[segment + 1], p);
    const double here = (closest_on(route, segment, p) - p).norm();
    const double next = (closest_on(route, segment + 1, p) - p).norm();
    if (u < 1.0 && here < next) break;
    ++segment;
  }
  return segment;
}

// The look-ahead point: lookahead_m along the route from the closest point of `segment`.
Eigen::Vector2d lookahead_point(const std::vector<Eigen::Vector2d>& route, std::size_t segment,
                                const Eigen::Vector2d& p, double lookahead_m) {
  Eigen::Vector2d target = closest_on(route, segment, p);
  double remaining = lookahead_m;
  for (std::size_t k = segment; remaining > 0.0 && k + 1 < route.size(); ++k) {
    const double left = (route[k + 1] - target).norm();
    if (left >= remaining) {
      target += remaining * (route[k + 1] - target).normalized();
      remaining = 0.0;
    } else {
      target = route[k + 1];
      remaining -= left;
    }
  }
  return target;
}

struct DriveCommand {
  double speed_mps;
  double turn_rate_radps;
};

// Pure pursuit: the arc through the look-ahead point has curvature 2·y / d²; slower in tight
// turns and before the goal, turning on the spot when the target is behind.
DriveCommand pursue(const Pose2& pose, const Eigen::Vector2d& target, double to_goal_m,
                    const DriveOptions& options) {
  const double max_w = deg_to_rad(options.max_turn_rate_deg_s);
  const Eigen::Vector2d local = pose.inverse() * target;
  const double distance = local.norm();
  const double curvature = distance > 1e-9 ? 2.0 * local.y() / (distance * distance) : 0.0;
  double speed = options.cruise_speed_mps;
  if (std::abs(curvature) > 1e-9) speed = std::min(speed, 0.8 * max_w / std::abs(curvature));
  speed = std::min(speed,
                   std::sqrt(2.0 * 0.5 * options.max_acceleration_mps2 * std::max(0.0, to_goal_m)));
  if (local.x() < 0.2 * distance) speed = 0.0;
  double turn = speed * curvature;
  if (speed == 0.0) turn = std::copysign(0.5 * max_w, local.y());
  return {speed, turn};
}

}  // namespace

Trajectory drive_route(const std::vector<Eigen::Vector2d>& waypoints, const DriveOptions& options,
                       double start_time_s, double start_pause_s) {
  options.validate();
  if (waypoints.size() < 2) throw ConfigError("route", "a drive needs at least two waypoints");
  const Eigen::Vector2d first_leg = waypoints[1] - waypoints[0];
  DifferentialDrive drive(options, Pose2(waypoints[0], std::atan2(first_leg.y(), first_leg.x())));
  const double dt = options.integration_step_s;
  double t = start_time_s;
  Trajectory samples;
  for (; t < start_time_s + start_pause_s; t += dt) samples.push_back({t, drive.pose()});
  double route_length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    route_length += (waypoints[i] - waypoints[i - 1]).norm();
  const double time_limit = t + 3.0 * route_length / options.cruise_speed_mps + 60.0;
  std::size_t segment = 0;
  while (true) {
    samples.push_back({t, drive.pose()});
    const Eigen::Vector2d p = drive.pose().translation();
    segment = current_segment(waypoints, segment, p);
    const Eigen::Vector2d target = lookahead_point(waypoints, segment, p, options.lookahead_m);
    const bool last_leg = segment + 2 >= waypoints.size();
    const double to_goal =
        last_leg ? (waypoints.back() - p).norm() : options.lookahead_m + 1e9;  // not there yet
    if (last_leg && to_goal < options.goal_tolerance_m) break;
    if (t > time_limit) throw ConfigError("route", "the drive did not reach the end of its route");
    const DriveCommand command = pursue(drive.pose(), target, to_goal, options);
    drive.step(command.speed_mps, command.turn_rate_radps, dt);
    t += dt;
  }
  drive.stop();
  for (int i = 0; i < 100; ++i) {
    t += dt;
    samples.push_back({t, drive.pose()});
  }
  return samples;
}

}  // namespace laserslam

#include "laserslam/navigation/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/validate.h"

namespace laserslam {

void NavigatorOptions::validate() const {
  validate_nested(vfh, "vfh");
  validate_nested(astar, "astar");
  require_positive(lookahead_m, "lookahead_m");
  require_positive(goal_tolerance_m, "goal_tolerance_m");
  require_positive(replan_period_s, "replan_period_s");
  require_positive(max_path_deviation_m, "max_path_deviation_m");
  require_positive(stuck_time_s, "stuck_time_s");
  require_positive(progress_m, "progress_m");
}

std::string_view describe(NavigationState state) {
  switch (state) {
    case NavigationState::kDriving:
      return "driving";
    case NavigationState::kReached:
      return "goal reached";
    case NavigationState::kNoPath:
      return "no path";
    case NavigationState::kStuck:
      return "stuck (no progress towards the goal)";
  }
  return "unknown";
}

namespace {

// Nearest point to p on segment a-b, as the fraction along it.
double project(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  return length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
}

}  // namespace

Navigator::Navigator(const NavigatorOptions& options, const Eigen::Vector2d& goal_m)
    : options_((options.validate(), options)),
      goal_(goal_m),
      vfh_(options.vfh),
      planner_(options.astar) {}

bool Navigator::plan(const Pose2& pose, const PlanningGrid& grid, double time_s) {
  ++plans_;
  last_plan_s_ = time_s;
  const PlannedPath planned = planner_.plan(grid, pose.translation(), goal_);
  last_status_ = planned.status;
  if (!planned.found()) return false;
  path_ = planned.waypoints;
  history_.push_back(path_);
  segment_ = 0;
  return true;
}

double Navigator::remaining_m(const Pose2& pose) const {
  if (path_.size() < 2) return (goal_ - pose.translation()).norm();
  const std::size_t i = std::min(segment_, path_.size() - 2);
  const double t = project(pose.translation(), path_[i], path_[i + 1]);
  const Eigen::Vector2d at = path_[i] + t * (path_[i + 1] - path_[i]);
  double remaining = (path_[i + 1] - at).norm();
  for (std::size_t k = i + 1; k + 1 < path_.size(); ++k)
    remaining += (path_[k + 1] - path_[k]).norm();
  return remaining;
}

Eigen::Vector2d Navigator::lookahead_point(const Pose2& pose) {
  if (path_.size() < 2) return goal_;
  // Advance along the path while a later segment is nearer (never backwards).
  const auto distance_to = [&](std::size_t i) {
    const double t = project(pose.translation(), path_[i], path_[i + 1]);
    return (path_[i] + t * (path_[i + 1] - path_[i]) - pose.translation()).norm();
  };
  for (std::size_t i = segment_ + 1; i + 1 < path_.size(); ++i) {
    if (distance_to(i) <= distance_to(segment_)) segment_ = i;
    if ((path_[i] - pose.translation()).norm() > 3.0 * options_.lookahead_m) break;
  }
  const double t = project(pose.translation(), path_[segment_], path_[segment_ + 1]);
  Eigen::Vector2d at = path_[segment_] + t * (path_[segment_ + 1] - path_[segment_]);
  double left = options_.lookahead_m;
  for (std::size_t k = segment_; k + 1 < path_.size(); ++k) {
    const double step = (path_[k + 1] - at).norm();
    if (step >= left) return at + (path_[k + 1] - at) * (left / step);
    left -= step;
    at = path_[k + 1];
  }
  return path_.back();
}

double Navigator::deviation_m(const Pose2& pose) const {
  if (path_.size() < 2) return std::numeric_limits<double>::infinity();
  const std::size_t i = std::min(segment_, path_.size() - 2);
  const double t = project(pose.translation(), path_[i], path_[i + 1]);
  return (path_[i] + t * (path_[i + 1] - path_[i]) - pose.translation()).norm();
}

bool Navigator::needs_plan(double time_s, const Pose2& pose, const PlanningGrid& grid) const {
  const bool blocked = path_.size() >= 2 && !path_traversable(grid, path_, segment_ + 1);
  const bool stale = time_s - last_plan_s_ >= options_.replan_period_s;
  return path_.empty() || blocked || stale || deviation_m(pose) > options_.max_path_deviation_m;
}

// Progress: the remaining distance along the path must keep falling. A new path restarts the
// measure (it may be longer) but not the clock. Stalled once, the navigator replans; stalled
// again (or without a planner), it is stuck.
Navigator::Progress Navigator::check_progress(double time_s, const Pose2& pose,
                                              const PlanningGrid* grid, bool replanned) {
  const double remaining = remaining_m(pose);
  if (replanned) {
    best_remaining_m_ = remaining;
  } else if (remaining < best_remaining_m_ - options_.progress_m) {
    best_remaining_m_ = remaining;
    last_progress_s_ = time_s;
    replanned_for_stall_ = false;
  }
  if (time_s - last_progress_s_ <= options_.stuck_time_s) return Progress::kMoving;
  if (!options_.use_planner || replanned_for_stall_) return Progress::kStuck;
  replanned_for_stall_ = true;
  last_progress_s_ = time_s;
  if (!plan(pose, *grid, time_s)) return Progress::kNoPath;
  best_remaining_m_ = remaining_m(pose);
  return Progress::kReplanned;
}

NavigationCommand Navigator::update(double time_s, const Pose2& pose, const LaserScan& scan,
                                    double speed_mps, const PlanningGrid* grid) {
  NavigationCommand command;
  if (!started_) {
    started_ = true;
    last_progress_s_ = time_s;
  }
  if ((goal_ - pose.translation()).norm() <= options_.goal_tolerance_m) {
    command.state = NavigationState::kReached;
    return command;
  }
  const auto no_path = [&](PlanStatus status) {
    command.state = NavigationState::kNoPath;
    command.plan_status = status;
    return command;
  };
  if (options_.use_planner) {
    if (grid == nullptr) return no_path(PlanStatus::kStartOutside);
    if (needs_plan(time_s, pose, *grid)) {
      command.replanned = true;
      if (!plan(pose, *grid, time_s)) return no_path(last_status_);
    }
  }
  switch (check_progress(time_s, pose, grid, command.replanned)) {
    case Progress::kMoving:
      break;
    case Progress::kReplanned:
      command.replanned = true;
      break;
    case Progress::kStuck:
      command.state = NavigationState::kStuck;
      return command;
    case Progress::kNoPath:
      command.replanned = true;
      return no_path(last_status_);
  }
  const Eigen::Vector2d target = options_.use_planner ? lookahead_point(pose) : goal_;
  const Eigen::Vector2d in_base = pose.inverse() * target;
  command.steering = vfh_.steer(scan, std::atan2(in_base.y(), in_base.x()), speed_mps);
  command.speed_mps = command.steering.speed_mps;
  command.turn_rate_radps = command.steering.turn_rate_radps;
  command.plan_status = last_status_;
  return command;
}

}  // namespace laserslam

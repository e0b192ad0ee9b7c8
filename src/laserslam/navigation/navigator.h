#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/navigation/astar.h"
#include "laserslam/navigation/planning_grid.h"
#include "laserslam/navigation/vector_field_histogram.h"

namespace laserslam {

struct NavigatorOptions {
  // Plan with A* and steer with VFH towards a point `lookahead_m` ahead on the path. Off: VFH
  // steers straight at the goal (the wheelchair paper's setup, which local minima trap).
  bool use_planner = true;
  VfhOptions vfh;
  AStarOptions astar;
  double lookahead_m = 1.5;
  double goal_tolerance_m = 0.3;
  double replan_period_s = 3.0;       // replan on the newest map this often anyway
  double max_path_deviation_m = 1.0;  // further off the path: replan from here
  // No progress (remaining distance down by progress_m) for this long: replan; still none
  // after as long again: stuck.
  double stuck_time_s = 10.0;
  double progress_m = 0.3;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("use_planner", use_planner);
    v("vfh", vfh);
    v("astar", astar);
    v("lookahead_m", lookahead_m);
    v("goal_tolerance_m", goal_tolerance_m);
    v("replan_period_s", replan_period_s);
    v("max_path_deviation_m", max_path_deviation_m);
    v("stuck_time_s", stuck_time_s);
    v("progress_m", progress_m);
  }
  void validate() const;
};

enum class NavigationState { kDriving, kReached, kNoPath, kStuck };

std::string_view describe(NavigationState state);

struct NavigationCommand {
  NavigationState state = NavigationState::kDriving;
  double speed_mps = 0.0;
  double turn_rate_radps = 0.0;
  bool replanned = false;
  PlanStatus plan_status = PlanStatus::kFound;  // of the last planning attempt
  SteeringCommand steering;
};

// The wheelchair's control cycle above localization: navigation (A* on the map, replanning when
// the path is blocked, left, stale or not progressing) and steering (VFH/VFH+ from the scan
// towards the path's lookahead point).
class Navigator {
 public:
  Navigator(const NavigatorOptions& options, const Eigen::Vector2d& goal_m);

  // One cycle at `time_s` from the estimated base pose and the newest scan. `grid` is the
  // current planning map (required when planning; pass a new one whenever the map changed).
  NavigationCommand update(double time_s, const Pose2& pose, const LaserScan& scan,
                           double speed_mps, const PlanningGrid* grid);

  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  std::size_t plans() const { return plans_; }
  const Eigen::Vector2d& goal() const { return goal_; }
  // Every path planned, for plots.
  const std::vector<std::vector<Eigen::Vector2d>>& plan_history() const { return history_; }

 private:
  enum class Progress { kMoving, kReplanned, kStuck, kNoPath };
  bool plan(const Pose2& pose, const PlanningGrid& grid, double time_s);
  // Distance of the pose from the current segment of the path (infinite without a path).
  double deviation_m(const Pose2& pose) const;
  // No path yet, the path blocked, stale, or left too far behind.
  bool needs_plan(double time_s, const Pose2& pose, const PlanningGrid& grid) const;
  Progress check_progress(double time_s, const Pose2& pose, const PlanningGrid* grid,
                          bool replanned);
  double remaining_m(const Pose2& pose) const;
  Eigen::Vector2d lookahead_point(const Pose2& pose);

  NavigatorOptions options_;
  Eigen::Vector2d goal_;
  VectorFieldHistogram vfh_;
  AStarPlanner planner_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<std::vector<Eigen::Vector2d>> history_;
  std::size_t segment_ = 0;  // path segment the chair is on
  std::size_t plans_ = 0;
  PlanStatus last_status_ = PlanStatus::kFound;
  double last_plan_s_ = -1e300;
  double best_remaining_m_ = 1e300;
  double last_progress_s_ = 0.0;
  bool replanned_for_stall_ = false;
  bool started_ = false;
};

}  // namespace laserslam

#include "laserslam/navigation/astar.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <queue>

#include "laserslam/common/validate.h"

namespace laserslam {

std::string_view describe(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "path found";
    case PlanStatus::kStartOutside:
      return "start is outside the map";
    case PlanStatus::kGoalOutside:
      return "goal is outside the map";
    case PlanStatus::kStartBlocked:
      return "start is inside an obstacle (or closer to one than the chair's radius)";
    case PlanStatus::kGoalBlocked:
      return "goal is inside an obstacle (or closer to one than the chair's radius)";
    case PlanStatus::kUnreachable:
      return "goal is unreachable: no collision-free path joins start and goal";
  }
  return "unknown";
}

void AStarOptions::validate() const { require_non_negative(snap_distance_m, "snap_distance_m"); }

double polyline_length_m(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

namespace {

struct Open {
  double f;
  std::uint32_t index;
  bool operator>(const Open& other) const {
    return f > other.f || (f == other.f && index > other.index);
  }
};

// Greedy string pulling: from each anchor jump to the furthest later path point whose straight
// segment stays traversable and costs no more (∫ cost factor ds) than the stretch of the A* path
// it replaces, so shortcuts remove the 8-connected staircase but never the detour that keeps the
// path off a wall.
std::vector<Eigen::Vector2d> smooth_path(const PlanningGrid& grid, const std::vector<Cell>& cells,
                                         const Eigen::Vector2d& start,
                                         const Eigen::Vector2d& goal) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(cells.size());
  for (const Cell& cell : cells) points.push_back(grid.center(cell));
  points.front() = start;
  points.back() = goal;
  std::vector<double> along(points.size(), 0.0);  // cumulative path cost
  for (std::size_t i = 1; i < points.size(); ++i) {
    along[i] = along[i - 1] + (points[i] - points[i - 1]).norm() * 0.5 *
                                  (grid.cost_factor(cells[i - 1]) + grid.cost_factor(cells[i]));
  }
  std::vector<Eigen::Vector2d> smoothed = {points.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < points.size()) {
    std::size_t best = anchor + 1;
    // Segments of up to kReach cells: a longer straight run just gets a waypoint every kReach
    // cells (collinear, harmless), and the search stays linear in the path length.
    constexpr std::size_t kReach = 150;
    for (std::size_t next = anchor + 2; next < points.size() && next <= anchor + kReach; ++next) {
      const double cost = grid.segment_cost(points[anchor], points[next]);
      if (cost <= along[next] - along[anchor] + 1e-9) best = next;
      // Far beyond the last success the segment will not come back: stop looking.
      if (next > best + 40) break;
    }
    smoothed.push_back(points[best]);
    anchor = best;
  }
  return smoothed;
}

}  // namespace

PlannedPath plan_path(const PlanningGrid& grid, const Eigen::Vector2d& start_m,
                      const Eigen::Vector2d& goal_m, const AStarOptions& options) {
  AStarPlanner planner(options);
  return planner.plan(grid, start_m, goal_m);
}

AStarPlanner::AStarPlanner(AStarOptions options) : options_(options) { options_.validate(); }

PlannedPath AStarPlanner::plan(const PlanningGrid& grid, const Eigen::Vector2d& start_m,
                               const Eigen::Vector2d& goal_m) {
  const AStarOptions& options = options_;
  PlannedPath result;
  const auto failed = [](PlanStatus status) {
    PlannedPath failure;
    failure.status = status;
    return failure;
  };
  const Cell start_cell = grid.cell_of(start_m);
  const Cell goal_cell = grid.cell_of(goal_m);
  if (!grid.contains(start_cell)) return failed(PlanStatus::kStartOutside);
  if (!grid.contains(goal_cell)) return failed(PlanStatus::kGoalOutside);
  const int snap = static_cast<int>(std::ceil(options.snap_distance_m / grid.resolution_m()));
  const auto start = grid.nearest_traversable(start_cell, snap);
  if (!start) return failed(PlanStatus::kStartBlocked);
  const auto goal = grid.nearest_traversable(goal_cell, snap);
  if (!goal) return failed(PlanStatus::kGoalBlocked);

  const std::size_t size =
      static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height());
  if (stamp_.size() != size || generation_ == std::numeric_limits<std::uint32_t>::max()) {
    g_.assign(size, 0.0F);
    parent_.assign(size, 0);
    stamp_.assign(size, 0);
    closed_.assign(size, 0);
    generation_ = 0;
  }
  const std::uint32_t generation = ++generation_;
  const auto g_of = [&](std::size_t i) {
    return stamp_[i] == generation ? g_[i] : std::numeric_limits<float>::infinity();
  };
  const double r = grid.resolution_m();
  const auto heuristic = [&](const Cell& c) {
    const double dx = std::abs(c.x - goal->x);
    const double dy = std::abs(c.y - goal->y);
    return r * ((dx + dy) + (std::numbers::sqrt2 - 2.0) * std::min(dx, dy));
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  const std::size_t start_index = grid.index(*start);
  const std::size_t goal_index = grid.index(*goal);
  g_[start_index] = 0.0F;
  stamp_[start_index] = generation;
  open.push({heuristic(*start), static_cast<std::uint32_t>(start_index)});
  constexpr std::array<std::array<int, 2>, 8> kSteps = {
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  const auto width = static_cast<std::size_t>(grid.width());
  bool found = false;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed_[top.index] == generation) continue;
    closed_[top.index] = generation;
    ++result.expansions;
    if (top.index == goal_index) {
      found = true;
      break;
    }
    if (options.max_expansions > 0 && result.expansions >= options.max_expansions) break;
    const Cell cell{static_cast<int>(top.index % width), static_cast<int>(top.index / width)};
    const double here_cost = grid.cost_factor(cell);
    for (const auto& step : kSteps) {
      const Cell next{cell.x + step[0], cell.y + step[1]};
      if (!grid.traversable(next)) continue;
      const bool diagonal = step[0] != 0 && step[1] != 0;
      // No corner cutting: a diagonal step needs both cells it passes between.
      if (diagonal && (!grid.traversable({cell.x + step[0], cell.y}) ||
                       !grid.traversable({cell.x, cell.y + step[1]}))) {
        continue;
      }
      const std::size_t next_index = grid.index(next);
      if (closed_[next_index] == generation) continue;
      const double length = diagonal ? r * std::numbers::sqrt2 : r;
      const double cost = g_[top.index] + length * 0.5 * (here_cost + grid.cost_factor(next));
      if (cost < g_of(next_index)) {
        g_[next_index] = static_cast<float>(cost);
        stamp_[next_index] = generation;
        parent_[next_index] = top.index;
        open.push({cost + heuristic(next), static_cast<std::uint32_t>(next_index)});
      }
    }
  }
  if (!found) {
    result.status = PlanStatus::kUnreachable;
    return result;
  }
  for (std::uint32_t i = static_cast<std::uint32_t>(goal_index);;) {
    result.cells.push_back({static_cast<int>(i % width), static_cast<int>(i / width)});
    if (i == start_index) break;
    i = parent_[i];
  }
  std::reverse(result.cells.begin(), result.cells.end());
  result.cost = g_[goal_index];
  result.status = PlanStatus::kFound;
  // The path starts and ends where asked unless those points were snapped off an obstacle.
  const Eigen::Vector2d from = grid.traversable(start_cell) ? start_m : grid.center(*start);
  const Eigen::Vector2d to = grid.traversable(goal_cell) ? goal_m : grid.center(*goal);
  if (options.smooth && result.cells.size() > 2) {
    result.waypoints = smooth_path(grid, result.cells, from, to);
  } else {
    for (const Cell& c : result.cells) result.waypoints.push_back(grid.center(c));
    result.waypoints.front() = from;
    result.waypoints.back() = to;
  }
  result.length_m = polyline_length_m(result.waypoints);
  return result;
}

bool path_traversable(const PlanningGrid& grid, const std::vector<Eigen::Vector2d>& waypoints,
                      std::size_t from_index) {
  for (std::size_t i = from_index; i + 1 < waypoints.size(); ++i) {
    if (!grid.segment_traversable(waypoints[i], waypoints[i + 1])) return false;
  }
  return true;
}

}  // namespace laserslam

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

namespace {

PlannedPath failed(PlanStatus status) {
  PlannedPath failure;
  failure.status = status;
  return failure;
}

constexpr std::array<std::array<int, 2>, 8> kSteps = {
    {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};

// The path's waypoints from `from` to `to` through the cells' centres, string-pulled if asked.
std::vector<Eigen::Vector2d> waypoints_of(const PlanningGrid& grid, const std::vector<Cell>& cells,
                                          const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                          bool smooth) {
  if (smooth && cells.size() > 2) return smooth_path(grid, cells, from, to);
  if (cells.size() < 2) return {to};  // start and goal in one cell
  std::vector<Eigen::Vector2d> waypoints;
  waypoints.reserve(cells.size());
  waypoints.push_back(from);
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) waypoints.push_back(grid.center(cells[i]));
  waypoints.push_back(to);
  return waypoints;
}

}  // namespace

PlannedPath AStarPlanner::plan(const PlanningGrid& grid, const Eigen::Vector2d& start_m,
                               const Eigen::Vector2d& goal_m) {
  const Cell start_cell = grid.cell_of(start_m);
  const Cell goal_cell = grid.cell_of(goal_m);
  if (!grid.contains(start_cell)) return failed(PlanStatus::kStartOutside);
  if (!grid.contains(goal_cell)) return failed(PlanStatus::kGoalOutside);
  const int snap = static_cast<int>(std::ceil(options_.snap_distance_m / grid.resolution_m()));
  const auto start = grid.nearest_traversable(start_cell, snap);
  if (!start) return failed(PlanStatus::kStartBlocked);
  const auto goal = grid.nearest_traversable(goal_cell, snap);
  if (!goal) return failed(PlanStatus::kGoalBlocked);
  PlannedPath result;
  const Search search_result = search(grid, *start, *goal);
  result.expansions = search_result.expansions;
  const std::optional<std::size_t> goal_index = search_result.goal_index;
  if (!goal_index) {
    result.status = PlanStatus::kUnreachable;
    return result;
  }
  result.cells = trace_back(grid, *goal_index, grid.index(*start));
  result.cost = g_[*goal_index];
  result.status = PlanStatus::kFound;
  // The path starts and ends where asked unless those points were snapped off an obstacle.
  const Eigen::Vector2d from = grid.traversable(start_cell) ? start_m : grid.center(*start);
  const Eigen::Vector2d to = grid.traversable(goal_cell) ? goal_m : grid.center(*goal);
  result.waypoints = waypoints_of(grid, result.cells, from, to, options_.smooth);
  result.length_m = polyline_length_m(result.waypoints);
  return result;
}

std::uint32_t AStarPlanner::new_generation(std::size_t cells) {
  if (stamp_.size() != cells || generation_ == std::numeric_limits<std::uint32_t>::max()) {
    g_.assign(cells, 0.0F);
    parent_.assign(cells, 0);
    stamp_.assign(cells, 0);
    closed_.assign(cells, 0);
    generation_ = 0;
  }
  return ++generation_;
}

AStarPlanner::Search AStarPlanner::search(const PlanningGrid& grid, const Cell& start,
                                          const Cell& goal) {
  const std::uint32_t generation = new_generation(static_cast<std::size_t>(grid.width()) *
                                                  static_cast<std::size_t>(grid.height()));
  const double r = grid.resolution_m();
  const auto heuristic = [&](const Cell& c) {
    const double dx = std::abs(c.x - goal.x);
    const double dy = std::abs(c.y - goal.y);
    return r * ((dx + dy) + (std::numbers::sqrt2 - 2.0) * std::min(dx, dy));
  };
  OpenList open;
  const std::size_t start_index = grid.index(start);
  const std::size_t goal_index = grid.index(goal);
  g_[start_index] = 0.0F;
  stamp_[start_index] = generation;
  open.push({heuristic(start), static_cast<std::uint32_t>(start_index)});
  const auto width = static_cast<std::size_t>(grid.width());
  Search out;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed_[top.index] == generation) continue;
    closed_[top.index] = generation;
    ++out.expansions;
    if (top.index == goal_index) {
      out.goal_index = goal_index;
      return out;
    }
    if (options_.max_expansions > 0 && out.expansions >= options_.max_expansions) break;
    const Cell cell{static_cast<int>(top.index % width), static_cast<int>(top.index / width)};
    for (const auto& step : kSteps) {
      const Cell next{cell.x + step[0], cell.y + step[1]};
      const std::optional<double> cost = step_cost(grid, cell, next, generation);
      if (!cost) continue;
      const std::size_t next_index = grid.index(next);
      const double g = g_[top.index] + *cost;
      if (g < (stamp_[next_index] == generation ? g_[next_index]
                                                : std::numeric_limits<float>::infinity())) {
        g_[next_index] = static_cast<float>(g);
        stamp_[next_index] = generation;
        parent_[next_index] = top.index;
        open.push({g + heuristic(next), static_cast<std::uint32_t>(next_index)});
      }
    }
  }
  return out;
}

std::optional<double> AStarPlanner::step_cost(const PlanningGrid& grid, const Cell& cell,
                                              const Cell& next, std::uint32_t generation) const {
  if (!grid.traversable(next)) return std::nullopt;
  const int dx = next.x - cell.x;
  const int dy = next.y - cell.y;
  const bool diagonal = dx != 0 && dy != 0;
  // No corner cutting: a diagonal step needs both cells it passes between.
  if (diagonal &&
      (!grid.traversable({cell.x + dx, cell.y}) || !grid.traversable({cell.x, cell.y + dy}))) {
    return std::nullopt;
  }
  if (closed_[grid.index(next)] == generation) return std::nullopt;
  const double r = grid.resolution_m();
  const double length = diagonal ? r * std::numbers::sqrt2 : r;
  return length * 0.5 * (grid.cost_factor(cell) + grid.cost_factor(next));
}

std::vector<Cell> AStarPlanner::trace_back(const PlanningGrid& grid, std::size_t goal_index,
                                           std::size_t start_index) const {
  const auto width = static_cast<std::size_t>(grid.width());
  std::vector<Cell> cells;
  for (std::uint32_t i = static_cast<std::uint32_t>(goal_index);;) {
    cells.push_back({static_cast<int>(i % width), static_cast<int>(i / width)});
    if (i == start_index) break;
    i = parent_[i];
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

bool path_traversable(const PlanningGrid& grid, const std::vector<Eigen::Vector2d>& waypoints,
                      std::size_t from_index) {
  for (std::size_t i = from_index; i + 1 < waypoints.size(); ++i) {
    if (!grid.segment_traversable(waypoints[i], waypoints[i + 1])) return false;
  }
  return true;
}

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/navigation/planning_grid.h"

namespace laserslam {

enum class PlanStatus {
  kFound,
  kStartOutside,  // start not on the map
  kGoalOutside,
  kStartBlocked,  // start within the inflation of an obstacle (no free cell near it)
  kGoalBlocked,
  kUnreachable,  // no traversable path joins them
};

std::string_view describe(PlanStatus status);

struct AStarOptions {
  // A start or goal within the inflation is moved to the nearest traversable cell within this
  // distance (a chair parked near a wall must still be able to leave); beyond it, it is blocked.
  double snap_distance_m = 0.3;
  // Remove the 8-connected staircase: replace runs of the path by straight segments that stay
  // traversable and no costlier than the stretch they replace.
  bool smooth = true;
  std::size_t max_expansions = 0;  // 0: unlimited

  template <typename Visitor>
  void visit(Visitor& v) {
    v("snap_distance_m", snap_distance_m);
    v("smooth", smooth);
    v("max_expansions", max_expansions);
  }
  void validate() const;
};

struct PlannedPath {
  PlanStatus status = PlanStatus::kUnreachable;
  std::vector<Eigen::Vector2d> waypoints;  // start ... goal (map frame), smoothed if asked
  std::vector<Cell> cells;                 // the raw 8-connected path
  double cost = 0.0;                       // Σ step length · cost factor (m)
  double length_m = 0.0;                   // of `waypoints`
  std::size_t expansions = 0;

  bool found() const { return status == PlanStatus::kFound; }
};

// A* on the planning grid: 8-connected (no corner cutting past a non-traversable cell), step
// cost = length · cost factor, octile-distance heuristic (admissible since every factor is at
// least 1). Ties are broken by cell index, so the path does not depend on the heap's order.
// The planner keeps its per-cell scratch arrays between calls (a replanning robot plans on
// grids of one size many times); a generation stamp marks which entries the current search set.
class AStarPlanner {
 public:
  explicit AStarPlanner(AStarOptions options = {});
  PlannedPath plan(const PlanningGrid& grid, const Eigen::Vector2d& start_m,
                   const Eigen::Vector2d& goal_m);

 private:
  struct Open {
    double f;
    std::uint32_t index;
    bool operator>(const Open& other) const {
      return f > other.f || (f == other.f && index > other.index);
    }
  };
  using OpenList = std::priority_queue<Open, std::vector<Open>, std::greater<>>;

  // Clears the scratch arrays when the grid's size changed (or the stamps ran out).
  std::uint32_t new_generation(std::size_t cells);
  // The goal's index once A* has expanded it (nullopt when the open list ran empty or the
  // expansion budget ran out) and the number of cells expanded.
  struct Search {
    std::optional<std::size_t> goal_index;
    std::size_t expansions = 0;
  };
  Search search(const PlanningGrid& grid, const Cell& start, const Cell& goal);
  // Cost of the step from `cell` to its neighbour `next`; nullopt when the step is not allowed.
  std::optional<double> step_cost(const PlanningGrid& grid, const Cell& cell, const Cell& next,
                                  std::uint32_t generation) const;
  std::vector<Cell> trace_back(const PlanningGrid& grid, std::size_t goal_index,
                               std::size_t start_index) const;

  AStarOptions options_;
  std::vector<float> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> stamp_;   // == generation_: g_ and parent_ are set
  std::vector<std::uint32_t> closed_;  // == generation_: expanded
  std::uint32_t generation_ = 0;
};

// One-off planning (allocates the scratch arrays).
PlannedPath plan_path(const PlanningGrid& grid, const Eigen::Vector2d& start_m,
                      const Eigen::Vector2d& goal_m, const AStarOptions& options = {});

// Whether a planned path still runs on traversable cells of `grid` from `from_index` on.
bool path_traversable(const PlanningGrid& grid, const std::vector<Eigen::Vector2d>& waypoints,
                      std::size_t from_index = 0);

double polyline_length_m(const std::vector<Eigen::Vector2d>& points);

}  // namespace laserslam

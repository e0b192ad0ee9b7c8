#include "laserslam/navigation/astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"

namespace laserslam {
namespace {

PlanningGridOptions bare_options(double radius = 0.2) {
  PlanningGridOptions options;
  options.robot_radius_m = radius;
  options.safety_margin_m = 0.0;
  options.comfort_distance_m = radius;
  options.wall_cost_weight = 0.0;
  return options;
}

// A grid of `width` × `height` cells at 0.1 m with boxes [x0, x1) × [y0, y1) (cells) blocked.
PlanningGrid grid_with(int width, int height, const std::vector<std::array<int, 4>>& boxes,
                       const PlanningGridOptions& options) {
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(width * height), 0);
  for (const auto& b : boxes) {
    for (int y = b[2]; y < b[3]; ++y) {
      for (int x = b[0]; x < b[1]; ++x) blocked[static_cast<std::size_t>(y * width + x)] = 1;
    }
  }
  return {blocked, width, height, 0.1, Eigen::Vector2d::Zero(), options};
}

TEST(PlanningGrid, InflatesObstaclesByTheRobotRadius) {
  const PlanningGrid grid = grid_with(40, 40, {{20, 21, 0, 40}}, bare_options(0.3));
  // The wall column x = 20 (2.0..2.1 m); cells whose centre is < 0.3 m from its edge are out.
  EXPECT_TRUE(grid.traversable(grid.cell_of({1.65, 1.0})));
  EXPECT_FALSE(grid.traversable(grid.cell_of({1.75, 1.0})));
  EXPECT_FALSE(grid.traversable(grid.cell_of({2.05, 1.0})));
  EXPECT_FALSE(grid.traversable(grid.cell_of({2.35, 1.0})));
  EXPECT_TRUE(grid.traversable(grid.cell_of({2.45, 1.0})));
  EXPECT_NEAR(grid.clearance_m(grid.cell_of({1.05, 1.0})), 0.95, 1e-6);
}

TEST(AStar, StraightLineInFreeSpaceIsOptimalAndSmoothed) {
  const PlanningGrid grid = grid_with(100, 60, {}, bare_options());
  const PlannedPath path = plan_path(grid, {0.55, 0.55}, {8.55, 5.55});
  ASSERT_TRUE(path.found());
  // Octile optimum on cells: 50 diagonal + 30 straight steps of 0.1 m.
  EXPECT_NEAR(path.cost, 5.0 * std::numbers::sqrt2 + 3.0, 1e-4);
  ASSERT_EQ(path.waypoints.size(), 2U) << "smoothing leaves one straight segment";
  EXPECT_NEAR(path.length_m, std::hypot(8.0, 5.0), 1e-9);
}

TEST(AStar, GoesAroundAWallWithoutCuttingCorners) {
  // A wall from the bottom up to y = 4 m at x = 5 m; start left, goal right, both at y = 1 m.
  const PlanningGrid grid = grid_with(100, 60, {{50, 52, 0, 40}}, bare_options(0.3));
  const PlannedPath path = plan_path(grid, {2.0, 1.0}, {8.0, 1.0});
  ASSERT_TRUE(path.found());
  double highest = 0.0;
  for (const auto& p : path.waypoints) highest = std::max(highest, p.y());
  EXPECT_GE(highest, 4.0 + 0.3);
  EXPECT_TRUE(path_traversable(grid, path.waypoints));
  // Between the any-angle optimum round the inflated wall end (rounded corners, ~9.0 m) and the
  // way over its square corners (4.7, 4.3), (5.5, 4.3), which is collision-free.
  const double square_corners = std::hypot(2.7, 3.3) + 0.8 + std::hypot(2.5, 3.3);
  EXPECT_GT(path.length_m, 8.9);
  EXPECT_LT(path.length_m, square_corners + 0.05);
}

TEST(AStar, WallCostKeepsThePathOffWallsWhereThereIsRoom) {
  // A 4 m wide corridor; start and goal 0.6 m from the lower wall (inside the comfort zone).
  PlanningGridOptions options;  // radius 0.45 + 0.1, comfort 1.2 m, weight 3
  const PlanningGrid grid = grid_with(200, 40, {{0, 200, 0, 1}, {0, 200, 39, 40}}, options);
  const PlannedPath path = plan_path(grid, {1.0, 0.7}, {19.0, 0.7});
  ASSERT_TRUE(path.found());
  // Along the middle stretch the path keeps about the comfort distance from the wall.
  const auto lowest_between = [](const PlannedPath& p, double x0, double x1) {
    double lowest = 1e9;
    for (std::size_t i = 0; i + 1 < p.waypoints.size(); ++i) {
      for (int k = 0; k <= 20; ++k) {
        const Eigen::Vector2d q =
            p.waypoints[i] + (p.waypoints[i + 1] - p.waypoints[i]) * (k / 20.0);
        if (q.x() >= x0 && q.x() <= x1) lowest = std::min(lowest, q.y());
      }
    }
    return lowest;
  };
  EXPECT_GT(lowest_between(path, 5.0, 15.0), 1.1);
  PlanningGridOptions no_wall_cost = options;
  no_wall_cost.wall_cost_weight = 0.0;
  const PlanningGrid plain = grid_with(200, 40, {{0, 200, 0, 1}, {0, 200, 39, 40}}, no_wall_cost);
  const PlannedPath straight = plan_path(plain, {1.0, 0.7}, {19.0, 0.7});
  EXPECT_NEAR(lowest_between(straight, 5.0, 15.0), 0.7, 0.06);  // within a cell
  EXPECT_LT(path.length_m, 1.05 * straight.length_m) << "the detour is short";
}

TEST(AStar, ReportsBadStartsAndGoals) {
  const PlanningGrid grid = grid_with(50, 50, {{20, 30, 20, 30}, {40, 41, 0, 50}}, bare_options());
  EXPECT_EQ(plan_path(grid, {-1.0, 1.0}, {1.0, 1.0}).status, PlanStatus::kStartOutside);
  EXPECT_EQ(plan_path(grid, {1.0, 1.0}, {1.0, 7.0}).status, PlanStatus::kGoalOutside);
  EXPECT_EQ(plan_path(grid, {2.5, 2.5}, {1.0, 1.0}).status, PlanStatus::kStartBlocked);
  EXPECT_EQ(plan_path(grid, {1.0, 1.0}, {2.5, 2.5}).status, PlanStatus::kGoalBlocked);
  // The wall at x = 4 m splits the map: the right strip cannot be reached.
  EXPECT_EQ(plan_path(grid, {1.0, 1.0}, {4.7, 2.5}).status, PlanStatus::kUnreachable);
  // A goal just inside the inflation is snapped to the nearest free cell.
  const PlannedPath snapped = plan_path(grid, {1.0, 1.0}, {1.85, 2.5});
  ASSERT_TRUE(snapped.found());
  EXPECT_LT((snapped.waypoints.back() - Eigen::Vector2d(1.85, 2.5)).norm(), 0.3);
  EXPECT_FALSE(describe(PlanStatus::kUnreachable).empty());
}

TEST(AStar, PathIsOptimalAgainstDijkstraOnRandomMaps) {
  // With the octile heuristic A* must return the same cost as an uninformed search.
  Rng rng = make_rng(3, 0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<std::array<int, 4>> boxes;
    for (int i = 0; i < 15; ++i) {
      const int x = static_cast<int>(uniform01(rng) * 55);
      const int y = static_cast<int>(uniform01(rng) * 55);
      boxes.push_back({x, x + 3 + static_cast<int>(uniform01(rng) * 6), y,
                       y + 3 + static_cast<int>(uniform01(rng) * 6)});
    }
    PlanningGridOptions options;
    const PlanningGrid grid = grid_with(64, 64, boxes, options);
    const Eigen::Vector2d start(0.3, 0.3);
    const Eigen::Vector2d goal(6.1, 6.1);
    const PlannedPath path = plan_path(grid, start, goal);
    if (!path.found()) continue;
    // Dijkstra by brute-force relaxation (Bellman-Ford style sweeps) over the same moves.
    const std::size_t n = 64 * 64;
    std::vector<double> cost(n, 1e30);
    const Cell s = grid.cell_of(start);
    cost[grid.index(s)] = 0.0;
    for (bool changed = true; changed;) {
      changed = false;
      for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
          const Cell c{x, y};
          if (!grid.traversable(c) || cost[grid.index(c)] >= 1e29) continue;
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const Cell m{x + dx, y + dy};
              if ((dx == 0 && dy == 0) || !grid.traversable(m)) continue;
              if (dx != 0 && dy != 0 &&
                  (!grid.traversable({x + dx, y}) || !grid.traversable({x, y + dy}))) {
                continue;
              }
              const double step = (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0) * 0.1 * 0.5 *
                                  (grid.cost_factor(c) + grid.cost_factor(m));
              if (cost[grid.index(c)] + step < cost[grid.index(m)] - 1e-9) {
                cost[grid.index(m)] = cost[grid.index(c)] + step;
                changed = true;
              }
            }
          }
        }
      }
    }
    EXPECT_NEAR(path.cost, cost[grid.index(grid.cell_of(goal))], 1e-3) << "trial " << trial;
  }
}

TEST(AStar, BlockedPathIsDetected) {
  const PlanningGrid open = grid_with(100, 60, {}, bare_options());
  const PlannedPath path = plan_path(open, {1.0, 3.0}, {9.0, 3.0});
  ASSERT_TRUE(path.found());
  EXPECT_TRUE(path_traversable(open, path.waypoints));
  const PlanningGrid closed = grid_with(100, 60, {{50, 52, 20, 40}}, bare_options());
  EXPECT_FALSE(path_traversable(closed, path.waypoints));
  const PlannedPath around = plan_path(closed, {1.0, 3.0}, {9.0, 3.0});
  ASSERT_TRUE(around.found());
  EXPECT_TRUE(path_traversable(closed, around.waypoints));
}

TEST(PlanningGridOptions, RejectsAbsurdValues) {
  PlanningGridOptions options;
  options.robot_radius_m = 0.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.comfort_distance_m = 0.1;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

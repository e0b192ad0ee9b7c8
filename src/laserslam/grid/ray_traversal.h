#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "laserslam/grid/cell.h"

namespace laserslam {

// Visits, in order, every cell whose interior the segment start→end crosses, from the cell of
// `start` to the cell of `end`, both included (Amanatides & Woo 1987, "A fast voxel traversal
// algorithm"). Where the segment passes exactly through a cell corner it steps diagonally, so
// no cell that the segment only touches at a corner is visited.
template <typename Visitor>
void traverse_ray(const Eigen::Vector2d& start_m, const Eigen::Vector2d& end_m, double resolution_m,
                  Visitor&& visit) {
  const Eigen::Vector2d start = start_m / resolution_m;
  const Eigen::Vector2d end = end_m / resolution_m;
  Cell cell{static_cast<int>(std::floor(start.x())), static_cast<int>(std::floor(start.y()))};
  const Cell last{static_cast<int>(std::floor(end.x())), static_cast<int>(std::floor(end.y()))};
  const Eigen::Vector2d delta = end - start;
  const int step_x = delta.x() > 0 ? 1 : -1;
  const int step_y = delta.y() > 0 ? 1 : -1;
  constexpr double kInfinity = 1e300;
  // Parameter t in [0, 1] along the segment at which the next x (y) cell boundary is crossed,
  // and the increment of t per cell.
  const double t_delta_x = delta.x() != 0.0 ? std::abs(1.0 / delta.x()) : kInfinity;
  const double t_delta_y = delta.y() != 0.0 ? std::abs(1.0 / delta.y()) : kInfinity;
  double t_max_x =
      delta.x() != 0.0 ? ((step_x > 0 ? cell.x + 1.0 : cell.x) - start.x()) / delta.x() : kInfinity;
  double t_max_y =
      delta.y() != 0.0 ? ((step_y > 0 ? cell.y + 1.0 : cell.y) - start.y()) / delta.y() : kInfinity;
  // The walk ends at `last`; the bound only guards against rounding at the very end.
  int remaining = std::abs(last.x - cell.x) + std::abs(last.y - cell.y);
  visit(cell);
  constexpr double kCornerTolerance = 1e-12;
  while (remaining > 0 && (cell.x != last.x || cell.y != last.y)) {
    const double difference = t_max_x - t_max_y;
    if (std::abs(difference) <= kCornerTolerance && cell.x != last.x && cell.y != last.y) {
      cell.x += step_x;
      cell.y += step_y;
      t_max_x += t_delta_x;
      t_max_y += t_delta_y;
      remaining -= 2;
    } else if ((difference < 0.0 && cell.x != last.x) || cell.y == last.y) {
      cell.x += step_x;
      t_max_x += t_delta_x;
      --remaining;
    } else {
      cell.y += step_y;
      t_max_y += t_delta_y;
      --remaining;
    }
    visit(cell);
  }
}

inline std::vector<Cell> ray_cells(const Eigen::Vector2d& start_m, const Eigen::Vector2d& end_m,
                                   double resolution_m) {
  std::vector<Cell> cells;
  traverse_ray(start_m, end_m, resolution_m, [&cells](const Cell& cell) { cells.push_back(cell); });
  return cells;
}

}  // namespace laserslam

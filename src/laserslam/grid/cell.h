#pragma once

#include <Eigen/Core>
#include <cmath>
#include <compare>

namespace laserslam {

// Integer cell coordinates. Cell (i, j) of a grid with resolution r covers
// [i·r, (i+1)·r) × [j·r, (j+1)·r) of the map frame.
struct Cell {
  int x = 0;
  int y = 0;
  // NOLINTNEXTLINE(modernize-use-nullptr): clang-tidy misreads the defaulted <=>'s 0 literal.
  auto operator<=>(const Cell&) const = default;
};

inline Cell cell_of(const Eigen::Vector2d& point_m, double resolution_m) {
  return {static_cast<int>(std::floor(point_m.x() / resolution_m)),
          static_cast<int>(std::floor(point_m.y() / resolution_m))};
}

inline Eigen::Vector2d cell_center(const Cell& cell, double resolution_m) {
  return {(cell.x + 0.5) * resolution_m, (cell.y + 0.5) * resolution_m};
}

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "laserslam/grid/cell.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/io/image.h"

namespace laserslam {

struct PlanningGridOptions {
  double robot_radius_m = 0.45;
  // Cells closer than robot_radius_m + safety_margin_m to an obstacle are not traversable (the
  // inflation), so a path of cell centres keeps the footprint clear of everything mapped.
  double safety_margin_m = 0.1;
  // Between the inflation border and comfort_distance_m of clearance a step costs up to
  // 1 + wall_cost_weight times its length (quadratic fall-off): paths keep off walls where there
  // is room and still squeeze through doors where there is not.
  double comfort_distance_m = 1.2;
  double wall_cost_weight = 3.0;
  // Occupancy-grid cells at or above this probability are obstacles; unknown cells are free
  // (optimistic planning: a wall becomes an obstacle once the laser sees it).
  double occupied_probability = 0.65;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("robot_radius_m", robot_radius_m);
    v("safety_margin_m", safety_margin_m);
    v("comfort_distance_m", comfort_distance_m);
    v("wall_cost_weight", wall_cost_weight);
    v("occupied_probability", occupied_probability);
  }
  void validate() const;
};

// A dense raster for planning: obstacles, their distance transform (clearance of every cell),
// the inflation and the wall-distance cost. Cell (0, 0) is at `origin_m` (lower-left corner).
class PlanningGrid {
 public:
  // `blocked`: width × height cells, row-major from the lower-left, non-zero = obstacle.
  PlanningGrid(std::vector<std::uint8_t> blocked, int width, int height, double resolution_m,
               const Eigen::Vector2d& origin_m, const PlanningGridOptions& options);
  // From a map_server-style image (row 0 at the top, 0 occupied / dark < 128 occupied).
  static PlanningGrid from_image(const GrayImage& image, double resolution_m,
                                 const Eigen::Vector2d& origin_m,
                                 const PlanningGridOptions& options);
  // The occupancy grid's cells within [min_m, max_m] (cells beyond the grid are unknown: free).
  static PlanningGrid from_occupancy(const OccupancyGrid& grid, const Eigen::Vector2d& min_m,
                                     const Eigen::Vector2d& max_m,
                                     const PlanningGridOptions& options);
  // The union of this grid's obstacles and the occupancy grid's (same raster).
  PlanningGrid with_obstacles_from(const OccupancyGrid& grid) const;
  // In place: obstacles := `base` (a raster of this size) ∪ the occupancy grid's occupied cells;
  // distances and costs are recomputed only when that changes anything. Returns whether it did.
  bool reset_obstacles(const std::vector<std::uint8_t>& base, const OccupancyGrid& grid);
  const std::vector<std::uint8_t>& obstacle_cells() const { return blocked_; }

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector2d& origin_m() const { return origin_m_; }
  const PlanningGridOptions& options() const { return options_; }

  bool contains(const Cell& cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
  }
  Cell cell_of(const Eigen::Vector2d& point_m) const;
  Eigen::Vector2d center(const Cell& cell) const;
  std::size_t index(const Cell& cell) const {
    return static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(cell.x);
  }

  bool blocked(const Cell& cell) const { return blocked_[index(cell)] != 0; }
  // Distance from the cell centre to the nearest obstacle (m); huge when there is none.
  double clearance_m(const Cell& cell) const { return clearance_m_[index(cell)]; }
  bool traversable(const Cell& cell) const {
    return contains(cell) && traversable_[index(cell)] != 0;
  }
  // Cost of moving one metre through the cell: 1 far from walls, up to 1 + wall_cost_weight.
  double cost_factor(const Cell& cell) const { return cost_factor_[index(cell)]; }
  double inflation_m() const { return options_.robot_radius_m + options_.safety_margin_m; }
  // Whether the straight segment between two points stays on traversable cells.
  bool segment_traversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // The segment's cost, ∫ cost factor ds (infinity when it leaves the traversable cells).
  double segment_cost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // The traversable cell nearest to `cell` within `max_cells` (ring search), if any.
  std::optional<Cell> nearest_traversable(const Cell& cell, int max_cells) const;

 private:
  void compute_costs();
  void set_clearance(std::size_t index, double clearance_m);

  std::vector<std::uint8_t> blocked_;
  int width_;
  int height_;
  double resolution_m_;
  Eigen::Vector2d origin_m_;
  PlanningGridOptions options_;
  std::vector<float> clearance_m_;
  std::vector<float> cost_factor_;
  std::vector<std::uint8_t> traversable_;
};

}  // namespace laserslam

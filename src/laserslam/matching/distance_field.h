#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/tiled_layer.h"

namespace laserslam {

struct DistanceFieldOptions {
  // Distances are kept up to this bound; farther cells read as exactly this far. It bounds the
  // cost of an update (a new obstacle touches a disc of this radius) and the matcher's reach.
  double max_distance_m = 0.5;
  // A cell becomes an obstacle when its occupancy probability reaches occupied_probability and
  // stops being one when it falls below free_probability (hysteresis: cells on the edge of a
  // wall, hit by some beams and grazed by others, would otherwise flip at every scan).
  double occupied_probability = 0.6;
  double free_probability = 0.45;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("max_distance_m", max_distance_m);
    v("occupied_probability", occupied_probability);
    v("free_probability", free_probability);
  }
  void validate() const;
};

// For every cell, the Euclidean distance from its centre to the nearest obstacle cell centre of
// an occupancy grid, clamped at max_distance_m, and which obstacle that is: the likelihood field
// of Thrun et al. ("Probabilistic Robotics", 6.4) in a form that follows a growing map. Each
// obstacle cell also keeps where in the cell its surface lies and which way it faces (running
// means of the hits and of the wall normals seen in the scans), so that near a wall the
// distance is measured to the wall itself, not to a cell centre up to half a cell away.
//
// Distance codes take one byte per cell (max_distance / 255 steps, 2 mm at the defaults), the
// nearest obstacle two, the surface two; all in copy-on-write tiles like the grid's, so
// particle copies share every tile neither of them changed. A new obstacle lowers the
// distances in its disc; an obstacle that turned free has the cells that were nearest to it
// search again (outwards, so the search ends at the next cell of the same wall).
class DistanceField {
 public:
  using Code = std::uint8_t;
  static constexpr Code kFar = 255;

  DistanceField(double resolution_m, const DistanceFieldOptions& options);
  // The field of every obstacle of `grid` (for a fixed map).
  static DistanceField from_grid(const OccupancyGrid& grid, const DistanceFieldOptions& options);

  double resolution_m() const { return resolution_m_; }
  double max_distance_m() const { return max_distance_m_; }
  // Grid values at which a cell becomes an obstacle and below which it stops being one (for
  // ScanInserter::insert_tracking).
  CellValue occupied_value() const { return occupied_value_; }
  CellValue free_value() const { return free_value_; }
  // Whether a grid value makes a new obstacle (from_grid, tests).
  bool is_obstacle(CellValue value) const {
    return value != kUnknownCell && (value & ~kUpdateMarker) >= occupied_value_;
  }
  bool is_obstacle_cell(const Cell& cell) const { return code(cell) == 0; }

  // Follows the grid after an insertion that produced `changes`. `hits` are the scan's end
  // points (map frame) with the angle of the surface normal at each (map frame, NaN unknown).
  void update(const InsertionChanges& changes, const std::vector<Eigen::Vector2d>& hits = {},
              const std::vector<float>& normal_angles_rad = {});
  void add_obstacle(const Cell& cell);

  // Where the surface of an obstacle cell lies: a point on it and its unit normal.
  struct Surface {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  };
  std::optional<Surface> surface(const Cell& obstacle) const;
  // The obstacle cell nearest to `cell` (cell-centre distance), if one is within reach.
  std::optional<Cell> nearest_obstacle(const Cell& cell) const;

  Code code(const Cell& cell) const { return layer_.value(cell); }
  // Calls visit(cell, code) for every cell of [min, max], row by row: one tile look-up per row
  // and tile instead of one per cell (the correlative search's inner loop).
  template <typename Visitor>
  void for_each_code_in(const Cell& min_cell, const Cell& max_cell, Visitor&& visit) const {
    layer_.for_each_in(min_cell, max_cell, std::forward<Visitor>(visit));
  }
  double distance_of_code(Code code) const { return code * metres_per_code_; }
  double distance_m(const Cell& cell) const { return distance_of_code(code(cell)); }

  struct Sample {
    double distance_m = 0.0;
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // d distance / d point
  };
  // Bilinear interpolation between the four nearest cell centres (smooth, for coarse matching).
  Sample sample(const Eigen::Vector2d& point_m) const;
  // Distance to the surface of the nearest obstacle, measured to a segment of about a cell
  // along the wall through the surface point (point-to-line within the cell, growing past the
  // end of a wall); the bilinear sample where no surface is known or nothing is near.
  Sample sample_surface(const Eigen::Vector2d& point_m) const;

  std::size_t allocated_tile_count() const { return layer_.allocated_tile_count(); }
  double shared_tile_bytes() const {
    return layer_.shared_tile_bytes() + nearest_.shared_tile_bytes() +
           surfaces_.shared_tile_bytes();
  }
  std::size_t unique_tile_bytes() const {
    return layer_.unique_tile_bytes() + nearest_.unique_tile_bytes() +
           surfaces_.unique_tile_bytes();
  }

 private:
  struct Offset {
    int dx = 0;
    int dy = 0;
    Code code = kFar;
    int in_tile = 0;  // dy · tile size + dx: the same offset within one tile
  };
  struct Kernel {
    int radius_cells = 0;
    // code_by_offset[|dy| * (radius + 1) + |dx|]: code of a cell at that offset from an obstacle.
    std::vector<Code> code_by_offset;
    // The offsets of the disc, nearest first, and where those of each code start.
    std::vector<Offset> by_distance;
    std::array<std::size_t, 257> first_with_code{};
    // Unit normal of each quantised surface angle (the matcher reads one per point and step).
    std::vector<Eigen::Vector2d> normals;
    Code at(int dx, int dy) const {
      return code_by_offset[static_cast<std::size_t>(std::abs(dy)) *
                                static_cast<std::size_t>(radius_cells + 1) +
                            static_cast<std::size_t>(std::abs(dx))];
    }
  };
  // Whether the kernel's disc around `cell` lies in one tile (the common case, about half the
  // cells at the defaults): its cells are then read without a tile lookup each.
  bool disc_in_one_tile(const Cell& cell) const;
  // The nearest obstacle of `cell`, knowing that none is nearer than `at_least` (the ring search
  // stops at the first obstacle); its code is kFar when none is within reach.
  Offset nearest_obstacle_offset(const Cell& cell, Code at_least) const;
  // Adds to `affected` the cells of the disc around `obstacle` (in one tile) whose nearest
  // obstacle it is, with their codes.
  void collect_affected_in_tile(const Cell& obstacle,
                                std::vector<std::pair<Cell, Code>>& affected) const;
  void set(const Cell& cell, const Offset& to_obstacle);
  void add_surface_hit(const Eigen::Vector2d& point_m, float normal_angle_rad);
  Surface unpack_surface(const Cell& obstacle, std::uint16_t packed) const;

  double resolution_m_ = 0.05;
  double max_distance_m_ = 0.5;
  double metres_per_code_ = 0.5 / kFar;
  CellValue occupied_value_ = kUnknownCell;
  CellValue free_value_ = kUnknownCell;
  std::shared_ptr<const Kernel> kernel_;  // shared by every copy
  TiledLayer<Code> layer_;                // distance codes
  TiledLayer<std::uint16_t>
      nearest_;  // offset to the nearest obstacle: (dx + 128) | (dy + 128) << 8
  TiledLayer<std::uint16_t> surfaces_;  // packed surface of obstacle cells (0: none seen)
};

}  // namespace laserslam

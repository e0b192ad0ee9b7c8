#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "laserslam/grid/cell.h"
#include "laserslam/grid/probability_values.h"

namespace laserslam {

struct GridOptions {
  double resolution_m = 0.05;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("resolution_m", resolution_m);
  }
  void validate() const;
};

// An occupancy grid of log-odds cells that grows as the map grows. Cells live in square tiles
// allocated on first write; growing only re-lays the table of tile pointers, never the cells.
// Tiles are shared between copies of a grid and copied on first write (copy-on-write), so the
// particles of a filter can hold whole maps for the price of the tiles they changed.
class OccupancyGrid {
 public:
  static constexpr int kTileBits = 6;
  static constexpr int kTileSize = 1 << kTileBits;  // cells per tile side
  static constexpr std::size_t kTileCells = std::size_t{kTileSize} * kTileSize;
  using Tile = std::array<CellValue, kTileCells>;

  explicit OccupancyGrid(GridOptions options = {});

  double resolution_m() const { return resolution_m_; }
  Cell cell_of(const Eigen::Vector2d& point_m) const {
    return laserslam::cell_of(point_m, resolution_m_);
  }
  Eigen::Vector2d cell_center(const Cell& cell) const {
    return laserslam::cell_center(cell, resolution_m_);
  }

  CellValue value(const Cell& cell) const;
  bool is_known(const Cell& cell) const { return value(cell) != kUnknownCell; }
  double probability(const Cell& cell) const { return probability_of(value(cell)); }
  double log_odds(const Cell& cell) const { return log_odds_of(value(cell)); }
  void set_value(const Cell& cell, CellValue value);
  void set_probability(const Cell& cell, double probability);

  // Grows the tile table to cover every cell in [min, max] (tiles themselves are allocated on
  // first write), so that mutable_value() can be called for them. Cheap when already covered.
  void reserve(const Cell& min_cell, const Cell& max_cell);
  // Cell storage for writing; the cell must lie in a reserved region. Allocates the tile, or
  // copies it when it is shared with another grid.
  CellValue& mutable_value(const Cell& cell) {
    const std::size_t slot = tile_slot(cell.x >> kTileBits, cell.y >> kTileBits);
    const auto index = static_cast<std::size_t>(((cell.y & (kTileSize - 1)) << kTileBits) |
                                                (cell.x & (kTileSize - 1)));
    return owned_tile(slot)[index];
  }
  // The cells of tile (tile_x, tile_y) for writing (row-major, kTileSize per row), for loops
  // that walk many cells of one tile; the tile must lie in a reserved region.
  CellValue* mutable_tile(int tile_x, int tile_y) {
    return owned_tile(tile_slot(tile_x, tile_y)).data();
  }
  static std::size_t index_in_tile(const Cell& cell) {
    return static_cast<std::size_t>(((cell.y & (kTileSize - 1)) << kTileBits) |
                                    (cell.x & (kTileSize - 1)));
  }

  // Bounds of the allocated tiles' cells (empty grid: nullopt) and of the observed cells.
  std::optional<std::pair<Cell, Cell>> allocated_bounds() const;
  std::optional<std::pair<Cell, Cell>> known_bounds() const;
  std::size_t allocated_tile_count() const;
  // Calls visit(tile_x, tile_y, const Tile*) for every allocated tile. While this grid lives, a
  // tile's address stands for its contents: a write through another grid sharing it copies it
  // first (the live view sends only the tiles whose address changed).
  template <typename Visit>
  void for_each_tile(Visit&& visit) const {
    for (int ty = 0; ty < tiles_high_; ++ty) {
      for (int tx = 0; tx < tiles_wide_; ++tx) {
        const std::shared_ptr<Tile>& tile =
            tiles_[tile_slot(tile_origin_.x + tx, tile_origin_.y + ty)];
        if (tile)
          visit(tile_origin_.x + tx, tile_origin_.y + ty, static_cast<const Tile*>(tile.get()));
      }
    }
  }
  // Tiles shared with another grid count once per grid; bytes of cell storage owned uniquely.
  std::size_t unique_tile_bytes() const;
  // Bytes of cell storage, each tile's divided by the number of grids sharing it: summed over
  // copies, the memory the copies hold together.
  double shared_tile_bytes() const;

 private:
  std::size_t tile_slot(int tile_x, int tile_y) const {
    return static_cast<std::size_t>(tile_y - tile_origin_.y) *
               static_cast<std::size_t>(tiles_wide_) +
           static_cast<std::size_t>(tile_x - tile_origin_.x);
  }
  bool has_tile_slot(int tile_x, int tile_y) const {
    return tile_x >= tile_origin_.x && tile_y >= tile_origin_.y &&
           tile_x < tile_origin_.x + tiles_wide_ && tile_y < tile_origin_.y + tiles_high_;
  }
  void grow_to(int tile_x_min, int tile_y_min, int tile_x_max, int tile_y_max);
  Tile& owned_tile(std::size_t slot) {
    std::shared_ptr<Tile>& tile = tiles_[slot];
    if (!tile || tile.use_count() > 1) make_owned(tile);
    return *tile;
  }
  static void make_owned(std::shared_ptr<Tile>& tile);

  double resolution_m_;
  Cell tile_origin_;  // tile coordinates of slot 0
  int tiles_wide_ = 0;
  int tiles_high_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;
};

}  // namespace laserslam

#include "laserslam/grid/occupancy_grid.h"

#include <algorithm>
#include <limits>

#include "laserslam/common/validate.h"

namespace laserslam {

void GridOptions::validate() const {
  require_positive(resolution_m, "resolution_m");
  require(resolution_m <= 10.0, "resolution_m", "must be at most 10 m per cell");
}

OccupancyGrid::OccupancyGrid(GridOptions options) : resolution_m_(options.resolution_m) {
  options.validate();
}

CellValue OccupancyGrid::value(const Cell& cell) const {
  const int tile_x = cell.x >> kTileBits;
  const int tile_y = cell.y >> kTileBits;
  if (!has_tile_slot(tile_x, tile_y)) return kUnknownCell;
  const auto& tile = tiles_[tile_slot(tile_x, tile_y)];
  if (!tile) return kUnknownCell;
  const auto index = static_cast<std::size_t>(((cell.y & (kTileSize - 1)) << kTileBits) |
                                              (cell.x & (kTileSize - 1)));
  return (*tile)[index];
}

void OccupancyGrid::set_value(const Cell& cell, CellValue value) {
  reserve(cell, cell);
  mutable_value(cell) = value;
}

void OccupancyGrid::set_probability(const Cell& cell, double probability) {
  set_value(cell, cell_value_from_log_odds(log_odds_from_probability(probability)));
}

void OccupancyGrid::reserve(const Cell& min_cell, const Cell& max_cell) {
  const int x0 = min_cell.x >> kTileBits;
  const int y0 = min_cell.y >> kTileBits;
  const int x1 = max_cell.x >> kTileBits;
  const int y1 = max_cell.y >> kTileBits;
  if (tiles_wide_ > 0 && has_tile_slot(x0, y0) && has_tile_slot(x1, y1)) return;
  if (tiles_wide_ == 0) {
    tile_origin_ = {x0, y0};
    tiles_wide_ = 1;
    tiles_high_ = 1;
    tiles_.assign(1, nullptr);
  }
  grow_to(std::min(x0, tile_origin_.x), std::min(y0, tile_origin_.y),
          std::max(x1, tile_origin_.x + tiles_wide_ - 1),
          std::max(y1, tile_origin_.y + tiles_high_ - 1));
}

void OccupancyGrid::grow_to(int tile_x_min, int tile_y_min, int tile_x_max, int tile_y_max) {
  // Grow by at least half the current size in each direction that grows, so that a map that
  // keeps growing re-lays its (small) pointer table only O(log n) times.
  const int grow_x = tiles_wide_ / 2;
  const int grow_y = tiles_high_ / 2;
  if (tile_x_min < tile_origin_.x) tile_x_min = std::min(tile_x_min, tile_origin_.x - grow_x);
  if (tile_y_min < tile_origin_.y) tile_y_min = std::min(tile_y_min, tile_origin_.y - grow_y);
  const int old_x_max = tile_origin_.x + tiles_wide_ - 1;
  const int old_y_max = tile_origin_.y + tiles_high_ - 1;
  if (tile_x_max > old_x_max) tile_x_max = std::max(tile_x_max, old_x_max + grow_x);
  if (tile_y_max > old_y_max) tile_y_max = std::max(tile_y_max, old_y_max + grow_y);
  const int wide = tile_x_max - tile_x_min + 1;
  const int high = tile_y_max - tile_y_min + 1;
  std::vector<std::shared_ptr<Tile>> tiles(static_cast<std::size_t>(wide) *
                                           static_cast<std::size_t>(high));
  for (int ty = 0; ty < tiles_high_; ++ty) {
    for (int tx = 0; tx < tiles_wide_; ++tx) {
      const int new_x = tile_origin_.x + tx - tile_x_min;
      const int new_y = tile_origin_.y + ty - tile_y_min;
      tiles[static_cast<std::size_t>(new_y) * static_cast<std::size_t>(wide) +
            static_cast<std::size_t>(new_x)] =
          std::move(tiles_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_wide_) +
                           static_cast<std::size_t>(tx)]);
    }
  }
  tiles_ = std::move(tiles);
  tile_origin_ = {tile_x_min, tile_y_min};
  tiles_wide_ = wide;
  tiles_high_ = high;
}

void OccupancyGrid::make_owned(std::shared_ptr<Tile>& tile) {
  if (!tile) {
    tile = std::make_shared<Tile>();
    tile->fill(kUnknownCell);
  } else {
    tile = std::make_shared<Tile>(*tile);
  }
}

std::optional<std::pair<Cell, Cell>> OccupancyGrid::allocated_bounds() const {
  std::optional<std::pair<Cell, Cell>> bounds;
  for (int ty = 0; ty < tiles_high_; ++ty) {
    for (int tx = 0; tx < tiles_wide_; ++tx) {
      if (!tiles_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_wide_) +
                  static_cast<std::size_t>(tx)]) {
        continue;
      }
      const Cell low{(tile_origin_.x + tx) * kTileSize, (tile_origin_.y + ty) * kTileSize};
      const Cell high{low.x + kTileSize - 1, low.y + kTileSize - 1};
      if (!bounds) {
        bounds = {low, high};
      } else {
        bounds->first = {std::min(bounds->first.x, low.x), std::min(bounds->first.y, low.y)};
        bounds->second = {std::max(bounds->second.x, high.x), std::max(bounds->second.y, high.y)};
      }
    }
  }
  return bounds;
}

std::optional<std::pair<Cell, Cell>> OccupancyGrid::known_bounds() const {
  const auto allocated = allocated_bounds();
  if (!allocated) return std::nullopt;
  Cell low{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  Cell high{std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};
  for (int ty = 0; ty < tiles_high_; ++ty) {
    for (int tx = 0; tx < tiles_wide_; ++tx) {
      const auto& tile =
          tiles_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_wide_) +
                 static_cast<std::size_t>(tx)];
      if (!tile) continue;
      for (int i = 0; i < kTileSize * kTileSize; ++i) {
        if ((*tile)[static_cast<std::size_t>(i)] == kUnknownCell) continue;
        const int x = (tile_origin_.x + tx) * kTileSize + (i & (kTileSize - 1));
        const int y = (tile_origin_.y + ty) * kTileSize + (i >> kTileBits);
        low = {std::min(low.x, x), std::min(low.y, y)};
        high = {std::max(high.x, x), std::max(high.y, y)};
      }
    }
  }
  if (low.x > high.x) return std::nullopt;
  return std::make_pair(low, high);
}

std::size_t OccupancyGrid::allocated_tile_count() const {
  return static_cast<std::size_t>(std::count_if(tiles_.begin(), tiles_.end(),
                                                [](const auto& tile) { return tile != nullptr; }));
}

std::size_t OccupancyGrid::unique_tile_bytes() const {
  std::size_t bytes = 0;
  for (const auto& tile : tiles_) {
    if (tile && tile.use_count() == 1) bytes += sizeof(Tile);
  }
  return bytes;
}

}  // namespace laserslam

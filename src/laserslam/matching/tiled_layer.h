#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "laserslam/grid/cell.h"

namespace laserslam {

// A per-cell layer derived from an occupancy grid (a distance field, ...), stored like the grid
// itself: 64×64-cell tiles allocated on first write, shared between copies and copied on first
// write, so that the particles of a filter pay only for the tiles they changed. Cells of a tile
// that was never written read as `fill`.
template <typename Value>
class TiledLayer {
 public:
  static constexpr int kTileBits = 6;
  static constexpr int kTileSize = 1 << kTileBits;
  static constexpr int kTileMask = kTileSize - 1;
  using Tile = std::array<Value, static_cast<std::size_t>(kTileSize) * kTileSize>;

  explicit TiledLayer(Value fill) : fill_(fill) {}

  Value fill() const { return fill_; }

  // The tile holding `cell`, or nullptr when none was written.
  const Tile* tile(int tile_x, int tile_y) const {
    if (!has_tile_slot(tile_x, tile_y)) return nullptr;
    return tiles_[tile_slot(tile_x, tile_y)].get();
  }
  static std::size_t index_in_tile(const Cell& cell) {
    return static_cast<std::size_t>(((cell.y & kTileMask) << kTileBits) | (cell.x & kTileMask));
  }

  Value value(const Cell& cell) const {
    const Tile* t = tile(cell.x >> kTileBits, cell.y >> kTileBits);
    return t != nullptr ? (*t)[index_in_tile(cell)] : fill_;
  }

  // Grows the tile table to cover [min, max]; cells there may then be written with mutable_value.
  void reserve(const Cell& min_cell, const Cell& max_cell);
  // Storage for writing a reserved cell: allocates the tile, or copies it when it is shared.
  Value& mutable_value(const Cell& cell) {
    std::shared_ptr<Tile>& t = tiles_[tile_slot(cell.x >> kTileBits, cell.y >> kTileBits)];
    if (!t || t.use_count() > 1) make_owned(t);
    return (*t)[index_in_tile(cell)];
  }

  // The tile holding cell (tile_x, tile_y), reserved, for writing (allocated or unshared first).
  Tile& mutable_tile(int tile_x, int tile_y) {
    std::shared_ptr<Tile>& t = tiles_[tile_slot(tile_x, tile_y)];
    if (!t || t.use_count() > 1) make_owned(t);
    return *t;
  }

  // Calls visit(cell, value) for every cell of [min, max] (row by row), tile by tile.
  template <typename Visitor>
  void for_each_in(const Cell& min_cell, const Cell& max_cell, Visitor&& visit) const {
    for (int y = min_cell.y; y <= max_cell.y; ++y) {
      for (int x = min_cell.x; x <= max_cell.x;) {
        const int tile_end = std::min(max_cell.x, (x | kTileMask));
        const Tile* t = tile(x >> kTileBits, y >> kTileBits);
        if (t == nullptr) {
          for (; x <= tile_end; ++x) visit(Cell{x, y}, fill_);
          continue;
        }
        // The row's cells are consecutive in the tile.
        const Value* value = t->data() + index_in_tile({x, y});
        for (; x <= tile_end; ++x) visit(Cell{x, y}, *value++);
      }
    }
  }

  std::size_t allocated_tile_count() const;
  // Bytes of tiles this layer holds alone (shared tiles are not counted).
  std::size_t unique_tile_bytes() const;
  // Bytes of tiles, each divided by the number of layers sharing it: summed over copies, the
  // memory the copies hold together.
  double shared_tile_bytes() const;
  // Calls visit(tile_x, tile_y, tile) for every allocated tile.
  template <typename Visitor>
  void for_each_tile(Visitor&& visit) const {
    for (int ty = 0; ty < tiles_high_; ++ty) {
      for (int tx = 0; tx < tiles_wide_; ++tx) {
        const auto& t = tiles_[tile_slot(origin_.x + tx, origin_.y + ty)];
        if (t) visit(origin_.x + tx, origin_.y + ty, *t);
      }
    }
  }

 private:
  bool has_tile_slot(int tile_x, int tile_y) const {
    return tile_x >= origin_.x && tile_y >= origin_.y && tile_x < origin_.x + tiles_wide_ &&
           tile_y < origin_.y + tiles_high_;
  }
  std::size_t tile_slot(int tile_x, int tile_y) const {
    return static_cast<std::size_t>(tile_y - origin_.y) * static_cast<std::size_t>(tiles_wide_) +
           static_cast<std::size_t>(tile_x - origin_.x);
  }
  void make_owned(std::shared_ptr<Tile>& t) const {
    if (!t) {
      t = std::make_shared<Tile>();
      t->fill(fill_);
    } else {
      t = std::make_shared<Tile>(*t);
    }
  }

  Value fill_;
  Cell origin_;  // tile coordinates of slot 0
  int tiles_wide_ = 0;
  int tiles_high_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;
};

template <typename Value>
void TiledLayer<Value>::reserve(const Cell& min_cell, const Cell& max_cell) {
  int x0 = min_cell.x >> kTileBits;
  int y0 = min_cell.y >> kTileBits;
  int x1 = max_cell.x >> kTileBits;
  int y1 = max_cell.y >> kTileBits;
  if (tiles_wide_ > 0 && has_tile_slot(x0, y0) && has_tile_slot(x1, y1)) return;
  if (tiles_wide_ > 0) {
    // Grow by at least half the current size on each side that grows (amortised O(1)).
    const int old_x1 = origin_.x + tiles_wide_ - 1;
    const int old_y1 = origin_.y + tiles_high_ - 1;
    if (x0 < origin_.x) x0 = std::min(x0, origin_.x - tiles_wide_ / 2);
    if (y0 < origin_.y) y0 = std::min(y0, origin_.y - tiles_high_ / 2);
    if (x1 > old_x1) x1 = std::max(x1, old_x1 + tiles_wide_ / 2);
    if (y1 > old_y1) y1 = std::max(y1, old_y1 + tiles_high_ / 2);
    x0 = std::min(x0, origin_.x);
    y0 = std::min(y0, origin_.y);
    x1 = std::max(x1, old_x1);
    y1 = std::max(y1, old_y1);
  }
  const int wide = x1 - x0 + 1;
  const int high = y1 - y0 + 1;
  std::vector<std::shared_ptr<Tile>> tiles(static_cast<std::size_t>(wide) *
                                           static_cast<std::size_t>(high));
  for (int ty = 0; ty < tiles_high_; ++ty) {
    for (int tx = 0; tx < tiles_wide_; ++tx) {
      tiles[static_cast<std::size_t>(origin_.y + ty - y0) * static_cast<std::size_t>(wide) +
            static_cast<std::size_t>(origin_.x + tx - x0)] =
          std::move(tiles_[tile_slot(origin_.x + tx, origin_.y + ty)]);
    }
  }
  tiles_ = std::move(tiles);
  origin_ = {x0, y0};
  tiles_wide_ = wide;
  tiles_high_ = high;
}

template <typename Value>
std::size_t TiledLayer<Value>::allocated_tile_count() const {
  std::size_t count = 0;
  for (const auto& t : tiles_) count += t ? 1 : 0;
  return count;
}

template <typename Value>
std::size_t TiledLayer<Value>::unique_tile_bytes() const {
  std::size_t bytes = 0;
  for (const auto& t : tiles_) bytes += (t && t.use_count() == 1) ? sizeof(Tile) : 0;
  return bytes;
}

template <typename Value>
double TiledLayer<Value>::shared_tile_bytes() const {
  double bytes = 0.0;
  for (const auto& t : tiles_) {
    if (t) bytes += static_cast<double>(sizeof(Tile)) / static_cast<double>(t.use_count());
  }
  return bytes;
}

}  // namespace laserslam

#include "laserslam/grid/scan_inserter.h"

#include <algorithm>

#include "laserslam/common/validate.h"
#include "laserslam/grid/ray_traversal.h"

namespace laserslam {

void InverseSensorModelOptions::validate() const {
  require_in_range(hit_probability, 0.5, 0.999, "hit_probability");
  require_in_range(miss_probability, 0.001, 0.5, "miss_probability");
  require_in_range(min_probability, 0.001, 0.5, "min_probability");
  require_in_range(max_probability, 0.5, 0.999, "max_probability");
  require(hit_probability > 0.5, "hit_probability",
          "must be > 0.5 (a hit is evidence of an obstacle)");
  require(miss_probability < 0.5, "miss_probability",
          "must be < 0.5 (a miss is evidence of free space)");
  require_in_range(hit_clearance_m, 0.0, 10.0, "hit_clearance_m");
}

ScanInserter::ScanInserter(InverseSensorModelOptions options)
    : hit_clearance_m_(options.hit_clearance_m) {
  options.validate();
  const double min_log_odds = log_odds_from_probability(options.min_probability);
  const double max_log_odds = log_odds_from_probability(options.max_probability);
  hit_table_ = make_update_table(log_odds_from_probability(options.hit_probability), min_log_odds,
                                 max_log_odds);
  miss_table_ = make_update_table(log_odds_from_probability(options.miss_probability), min_log_odds,
                                  max_log_odds);
}

template <typename OnUpdate>
std::size_t ScanInserter::insert_impl(const RangeData& data, OccupancyGrid& grid,
                                      OnUpdate&& on_update) const {
  const double resolution = grid.resolution_m();
  Cell low = grid.cell_of(data.origin);
  Cell high = low;
  const auto extend = [&](const Eigen::Vector2d& point) {
    const Cell cell = grid.cell_of(point);
    low = {std::min(low.x, cell.x), std::min(low.y, cell.y)};
    high = {std::max(high.x, cell.x), std::max(high.y, cell.y)};
  };
  for (const auto& point : data.hits) extend(point);
  for (const auto& point : data.misses) extend(point);
  grid.reserve(low, high);

  // Updated cells carry kUpdateMarker until the end of the scan; they are listed to clear it.
  std::vector<CellValue*> updated;
  updated.reserve(data.hits.size() * 8 + 256);
  const auto apply = [&](const Cell& cell, CellValue& value, const std::vector<CellValue>& table) {
    if ((value & kUpdateMarker) != 0) return;
    const CellValue before = value;
    value = table[value];
    on_update(cell, before, static_cast<CellValue>(value & ~kUpdateMarker));
    updated.push_back(&value);
  };
  for (const auto& point : data.hits) {
    const Cell cell = grid.cell_of(point);
    apply(cell, grid.mutable_value(cell), hit_table_);
  }
  // Rays mostly stay within one tile for many cells: look the tile up only when it changes.
  Cell current_tile{0, 0};
  CellValue* tile = nullptr;
  const auto free_ray = [&](const Eigen::Vector2d& end, bool ends_in_hit) {
    const Cell end_cell = grid.cell_of(end);
    Eigen::Vector2d free_end = end;
    if (ends_in_hit && hit_clearance_m_ > 0.0) {
      const double length = (end - data.origin).norm();
      if (length <= hit_clearance_m_) return;
      free_end = data.origin + (end - data.origin) * ((length - hit_clearance_m_) / length);
    }
    traverse_ray(data.origin, free_end, resolution, [&](const Cell& cell) {
      if (ends_in_hit && cell == end_cell) return;
      const Cell cell_tile{cell.x >> OccupancyGrid::kTileBits, cell.y >> OccupancyGrid::kTileBits};
      if (tile == nullptr || cell_tile != current_tile) {
        tile = grid.mutable_tile(cell_tile.x, cell_tile.y);
        current_tile = cell_tile;
      }
      apply(cell, tile[OccupancyGrid::index_in_tile(cell)], miss_table_);
    });
  };
  for (const auto& point : data.hits) free_ray(point, true);
  for (const auto& point : data.misses) free_ray(point, false);
  for (CellValue* value : updated) *value = static_cast<CellValue>(*value & ~kUpdateMarker);
  return updated.size();
}

std::size_t ScanInserter::insert(const RangeData& data, OccupancyGrid& grid) const {
  return insert_impl(data, grid, [](const Cell&, CellValue, CellValue) {});
}

InsertionChanges ScanInserter::insert_tracking(const RangeData& data, OccupancyGrid& grid,
                                               CellValue occupied_value,
                                               CellValue free_value) const {
  InsertionChanges changes;
  const auto at_least = [](CellValue value, CellValue threshold) {
    return value != kUnknownCell && value >= threshold;
  };
  changes.cells_updated =
      insert_impl(data, grid, [&](const Cell& cell, CellValue before, CellValue after) {
        if (at_least(after, occupied_value) && !at_least(before, occupied_value)) {
          changes.became_occupied.push_back(cell);
        }
        if (at_least(before, free_value) && !at_least(after, free_value)) {
          changes.became_free.push_back(cell);
        }
      });
  return changes;
}

}  // namespace laserslam

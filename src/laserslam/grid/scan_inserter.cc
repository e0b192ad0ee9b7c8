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
}

ScanInserter::ScanInserter(InverseSensorModelOptions options) {
  options.validate();
  const double min_log_odds = log_odds_from_probability(options.min_probability);
  const double max_log_odds = log_odds_from_probability(options.max_probability);
  hit_table_ = make_update_table(log_odds_from_probability(options.hit_probability), min_log_odds,
                                 max_log_odds);
  miss_table_ = make_update_table(log_odds_from_probability(options.miss_probability), min_log_odds,
                                  max_log_odds);
}

std::size_t ScanInserter::insert(const RangeData& data, OccupancyGrid& grid) const {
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
  const auto apply = [&updated](CellValue& value, const std::vector<CellValue>& table) {
    if ((value & kUpdateMarker) != 0) return;
    value = table[value];
    updated.push_back(&value);
  };
  for (const auto& point : data.hits) apply(grid.mutable_value(grid.cell_of(point)), hit_table_);
  // Rays mostly stay within one tile for many cells: look the tile up only when it changes.
  Cell current_tile{0, 0};
  CellValue* tile = nullptr;
  const auto free_ray = [&](const Eigen::Vector2d& end, bool ends_in_hit) {
    const Cell end_cell = grid.cell_of(end);
    traverse_ray(data.origin, end, resolution, [&](const Cell& cell) {
      if (ends_in_hit && cell == end_cell) return;
      const Cell cell_tile{cell.x >> OccupancyGrid::kTileBits, cell.y >> OccupancyGrid::kTileBits};
      if (tile == nullptr || cell_tile != current_tile) {
        tile = grid.mutable_tile(cell_tile.x, cell_tile.y);
        current_tile = cell_tile;
      }
      apply(tile[OccupancyGrid::index_in_tile(cell)], miss_table_);
    });
  };
  for (const auto& point : data.hits) free_ray(point, true);
  for (const auto& point : data.misses) free_ray(point, false);
  for (CellValue* value : updated) *value = static_cast<CellValue>(*value & ~kUpdateMarker);
  return updated.size();
}

}  // namespace laserslam

#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/grid/cell.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/grid/range_data.h"

namespace laserslam {

// The inverse sensor model: how much one observation changes a cell's belief.
struct InverseSensorModelOptions {
  double hit_probability = 0.7;   // p(occupied | beam ends in the cell)
  double miss_probability = 0.4;  // p(occupied | beam passes through the cell)
  double min_probability = 0.12;  // clamp, so that a cell can change its mind
  double max_probability = 0.97;
  // Free-space updates of a ray stop this far short of its hit. Rays that meet a wall at a
  // shallow angle cross the wall's cells just before they end and would erode it; a scan
  // matcher wants the wall whole. 0 updates the whole ray.
  double hit_clearance_m = 0.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("hit_probability", hit_probability);
    v("miss_probability", miss_probability);
    v("min_probability", min_probability);
    v("max_probability", max_probability);
    v("hit_clearance_m", hit_clearance_m);
  }
  void validate() const;
};

// What one insert() changed, for structures derived from the map (a scan matcher's distance
// field): the cells whose value rose to the occupied threshold or fell below the free one.
struct InsertionChanges {
  std::size_t cells_updated = 0;
  std::vector<Cell> became_occupied;
  std::vector<Cell> became_free;
};

// Integrates range data into an occupancy grid: every cell a ray crosses gets a miss, the cell
// of each end point a hit. Each cell is updated at most once per scan and hits win over misses
// (as in Cartographer), so rays that graze a wall do not erase it.
class ScanInserter {
 public:
  explicit ScanInserter(InverseSensorModelOptions options = {});

  // Returns the number of cells updated.
  std::size_t insert(const RangeData& data, OccupancyGrid& grid) const;
  // The same update, listing the cells whose value rose from below `occupied_value` to at least
  // it (unknown cells count as below), and those that fell from at least `free_value` to below
  // it. With free_value < occupied_value the gap is a hysteresis: a cell on the edge of a wall,
  // hit by some beams and grazed by others, does not flip back and forth.
  InsertionChanges insert_tracking(const RangeData& data, OccupancyGrid& grid,
                                   CellValue occupied_value, CellValue free_value) const;
  InsertionChanges insert_tracking(const RangeData& data, OccupancyGrid& grid,
                                   CellValue occupied_value) const {
    return insert_tracking(data, grid, occupied_value, occupied_value);
  }

 private:
  template <typename OnUpdate>
  std::size_t insert_impl(const RangeData& data, OccupancyGrid& grid, OnUpdate&& on_update) const;

  double hit_clearance_m_ = 0.0;
  std::vector<CellValue> hit_table_;
  std::vector<CellValue> miss_table_;
};

}  // namespace laserslam

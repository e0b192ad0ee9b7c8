#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/grid/range_data.h"

namespace laserslam {

// The inverse sensor model: how much one observation changes a cell's belief.
struct InverseSensorModelOptions {
  double hit_probability = 0.7;   // p(occupied | beam ends in the cell)
  double miss_probability = 0.4;  // p(occupied | beam passes through the cell)
  double min_probability = 0.12;  // clamp, so that a cell can change its mind
  double max_probability = 0.97;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("hit_probability", hit_probability);
    v("miss_probability", miss_probability);
    v("min_probability", min_probability);
    v("max_probability", max_probability);
  }
  void validate() const;
};

// Integrates range data into an occupancy grid: every cell a ray crosses gets a miss, the cell
// of each end point a hit. Each cell is updated at most once per scan and hits win over misses
// (as in Cartographer), so rays that graze a wall do not erase it.
class ScanInserter {
 public:
  explicit ScanInserter(InverseSensorModelOptions options = {});

  // Returns the number of cells updated.
  std::size_t insert(const RangeData& data, OccupancyGrid& grid) const;

 private:
  std::vector<CellValue> hit_table_;
  std::vector<CellValue> miss_table_;
};

}  // namespace laserslam

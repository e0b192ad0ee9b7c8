#pragma once

#include <cstddef>
#include <utility>

#include "laserslam/geometry/pose2.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/distance_field.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// An occupancy grid and the distance field a scan matcher reads from it, kept in step: every
// scan goes into the grid and the field follows the cells that became or stopped being
// obstacles, with the scan's surface normals (the field measures distances to wall surfaces).
struct MatchableMap {
  OccupancyGrid grid;
  DistanceField field;

  MatchableMap(const GridOptions& grid_options, const DistanceFieldOptions& field_options)
      : grid(grid_options), field(grid_options.resolution_m, field_options) {}
  MatchableMap(OccupancyGrid initial_grid, DistanceField initial_field)
      : grid(std::move(initial_grid)), field(std::move(initial_field)) {}

  // Inserts `scan` taken with the base at `base_pose` (map frame). Returns the cells updated.
  std::size_t insert(const LaserScan& scan, const Pose2& base_pose, const RangeDataOptions& range,
                     const ScanInserter& inserter);
};

}  // namespace laserslam

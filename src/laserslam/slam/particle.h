#pragma once

#include <cstddef>
#include <memory>

#include "laserslam/geometry/pose2.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/matching/distance_field.h"

namespace laserslam {

// One node of a particle's path: its pose at one filter update. Particles share their common
// past (GMapping's trajectory tree), so resampling copies a pointer, not a path.
struct TrajectoryNode {
  std::size_t update = 0;  // ordinal of the filter update (0 = the first scan)
  Pose2 pose;
  std::shared_ptr<TrajectoryNode> parent;

  TrajectoryNode(std::size_t update_index, const Pose2& node_pose,
                 std::shared_ptr<TrajectoryNode> parent_node)
      : update(update_index), pose(node_pose), parent(std::move(parent_node)) {}
  // Releases a long chain without one recursive destructor call per node.
  ~TrajectoryNode();
  TrajectoryNode(const TrajectoryNode&) = delete;
  TrajectoryNode& operator=(const TrajectoryNode&) = delete;
};

// One hypothesis of a Rao-Blackwellized filter: a path and the map built along it. Copying a
// particle (resampling) shares every map tile; tiles are copied when one of the copies writes.
struct Particle {
  Pose2 pose;               // base pose at the last update
  double log_weight = 0.0;  // normalised importance weight (log)
  double log_score = 0.0;   // accumulated log weight factors, kept across resampling
  OccupancyGrid grid;
  DistanceField field;
  std::shared_ptr<TrajectoryNode> history;

  Particle(const OccupancyGrid& initial_grid, const DistanceField& initial_field)
      : grid(initial_grid), field(initial_field) {}
};

}  // namespace laserslam

#pragma once

#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/slam/graph/graph_slam.h"

namespace laserslam {

// A loop closure as a run's report shows it (report.html's map and time line, docs/report.md):
// the back end fills one in per closure it took, in SlamJobResult::loop_closure_marks. Poses
// are in the map frame at the end of the run, as in trajectory.tum.
struct LoopClosureMark {
  double timestamp_s = 0.0;  // of the node's scan
  Pose2 node_pose;           // the node, as the graph estimates it
  Pose2 matched_pose;        // where the match puts the node: submap's pose · match's relative
  // The robust loss's weight on the constraint at the end (1: agrees with the graph); below
  // kDownWeightedBelow the closure counts as down-weighted (the graph's
  // `loop_closures_down_weighted` metric counts the same).
  double weight = 1.0;
  double score = 0.0;  // the match's score, in [0, 1]

  static constexpr double kDownWeightedBelow = 0.5;
  bool accepted() const { return weight >= kDownWeightedBelow; }
};

// The closures the back end took, where its current solution puts their nodes.
std::vector<LoopClosureMark> loop_closure_marks(const GraphSlam& graph);

}  // namespace laserslam

#include "laserslam/pipelines/outputs/loop_closure_mark.h"

namespace laserslam {

std::vector<LoopClosureMark> loop_closure_marks(const GraphSlam& graph) {
  std::vector<LoopClosureMark> marks;
  for (const LoopClosureEvent& closure : graph.loop_closures()) {
    marks.push_back({closure.timestamp_s, graph.node_pose(closure.node),
                     graph.submap_pose(closure.submap) * closure.relative, closure.weight,
                     closure.score});
  }
  return marks;
}

}  // namespace laserslam

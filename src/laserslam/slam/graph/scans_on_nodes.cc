#include "laserslam/slam/graph/scans_on_nodes.h"

namespace laserslam {

void ScansOnNodes::add(double timestamp_s, const LocalScan& scan, std::size_t node_count) {
  if (scan.node) anchor_ = scan.local_pose;
  records_.push_back({timestamp_s, node_count - 1, Pose2::between(anchor_, scan.local_pose)});
  if (scan.node) node_scans_.push_back(records_.size() - 1);
}

StampedPose2 ScansOnNodes::resolve(const GraphSlam& graph, const Record& record) const {
  return {record.timestamp_s, graph.node_pose(record.node) * record.offset};
}

Trajectory ScansOnNodes::resolve(const GraphSlam& graph) const {
  Trajectory trajectory;
  trajectory.reserve(records_.size());
  for (const Record& record : records_) trajectory.push_back(resolve(graph, record));
  return trajectory;
}

StampedPose2 ScansOnNodes::latest(const GraphSlam& graph) const {
  return resolve(graph, records_.back());
}

}  // namespace laserslam

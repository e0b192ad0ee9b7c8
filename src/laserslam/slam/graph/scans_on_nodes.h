#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/slam/graph/graph_slam.h"
#include "laserslam/slam/graph/local_slam.h"

namespace laserslam {

// Where each scan lies relative to the last node at or before it (in the local frame), so that
// every scan follows its node when the back end moves the nodes: the graph method's trajectory
// (one pose per scan) is the nodes' current poses times these offsets.
class ScansOnNodes {
 public:
  // `node_count`: the graph's nodes after `scan`'s node (if it became one) was added.
  void add(double timestamp_s, const LocalScan& scan, std::size_t node_count);

  // Every scan at its node's current pose in `graph`.
  Trajectory resolve(const GraphSlam& graph) const;
  // The newest scan the same way (what a live page shows as the current pose); needs a scan.
  StampedPose2 latest(const GraphSlam& graph) const;

  std::size_t size() const { return records_.size(); }
  // The scans that became nodes, by their ordinal among all scans.
  const std::vector<std::size_t>& node_scans() const { return node_scans_; }

 private:
  struct Record {
    double timestamp_s = 0.0;
    std::size_t node = 0;
    Pose2 offset;
  };
  StampedPose2 resolve(const GraphSlam& graph, const Record& record) const;

  std::vector<Record> records_;
  std::vector<std::size_t> node_scans_;
  Pose2 anchor_;
};

}  // namespace laserslam

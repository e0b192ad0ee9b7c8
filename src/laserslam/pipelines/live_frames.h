#pragma once

#include <vector>

#include "laserslam/report/live_feed.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

// The live page's frames (--serve) from the estimators' state: each records the pose and, when
// the feed wants a frame, hands one over (the map as a copy-on-write copy of the grid).
void publish_rbpf(LiveFeed& feed, const Rbpf& filter, double timestamp_s,
                  const MapExportOptions& map_export);
void publish_fastslam(LiveFeed& feed, const FastSlam& filter, const Pose2& estimate,
                      double timestamp_s, const std::vector<Eigen::Vector2d>& plan,
                      const OccupancyGrid& map);

// The last frame: the job's own map and final pose.
LiveFrame final_frame(const Trajectory& trajectory, const OccupancyGrid& map,
                      const MapExportOptions& map_export);

}  // namespace laserslam

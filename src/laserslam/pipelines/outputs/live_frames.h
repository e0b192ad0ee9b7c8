#pragma once

#include <optional>
#include <vector>

#include "laserslam/report/live_feed.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

// The live page's frames (--serve) from the estimators' state: each records the pose and, when
// the feed wants a frame, hands one over (the map as a copy-on-write copy of the grid).
//
// The RBPF moves its particles only at updates (every half metre or so); between them the scan's
// pose is the last update's pose moved by the odometry since (Rbpf::last_odometry(): the
// odometry, or the tracked pose without), which is what the page shows as the current pose.
class RbpfLivePublisher {
 public:
  void publish(LiveFeed& feed, const Rbpf& filter, double timestamp_s,
               const MapExportOptions& map_export);

 private:
  std::size_t updates_ = 0;
  std::optional<Pose2> odometry_at_update_;
};
void publish_fastslam(LiveFeed& feed, const FastSlam& filter, const Pose2& estimate,
                      double timestamp_s, const std::vector<Eigen::Vector2d>& plan,
                      const OccupancyGrid& map);

// The last frame: the job's own map and final pose.
LiveFrame final_frame(const Trajectory& trajectory, const OccupancyGrid& map,
                      const MapExportOptions& map_export);

}  // namespace laserslam

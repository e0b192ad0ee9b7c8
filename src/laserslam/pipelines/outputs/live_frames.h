#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "laserslam/report/live_feed.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/graph/scans_on_nodes.h"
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
// How the graph method's live map follows the back end (GraphLivePublisher).
struct GraphLiveOptions {
  // A rebuild inserts every node's scan again: at most one per this many seconds, and at most
  // this share of the time (after a rebuild that took t, none for t / share), so that a long log's
  // rebuilds cannot take over the run.
  double rebuild_min_period_s = 1.0;
  double rebuild_max_share = 0.1;
};

// The graph method's frames: the newest scan's pose through its node's current pose, the
// trajectory, the loop closures and a map that follows the optimised graph (Cartographer and
// slam_toolbox show the same). Each new node's scan goes into a live grid at its node's pose
// as the graph has it then; when the back end applies a solution the grid is rebuilt from
// every node at its solved pose (rate-limited by GraphLiveOptions) and the next frame carries
// the whole trajectory anew, with the loop closures, as that solution places them. New loop
// closures go out with the next frame either way. While no page watches, frames carry the pose
// only and the map is not kept: a page that connects gets it rebuilt.
class GraphLivePublisher {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic; empty: std::chrono::steady_clock
  explicit GraphLivePublisher(GraphLiveOptions options = {}, Clock clock = {});

  // After every scan; `scans` ends with the scan just added.
  void publish(LiveFeed& feed, const GraphSlam& graph, const ScansOnNodes& scans,
               const MapExportOptions& map_export);
  std::size_t rebuilds() const { return rebuilds_; }

 private:
  double now_s() const;
  void rebuild(const GraphSlam& graph);

  GraphLiveOptions options_;
  Clock clock_;
  std::optional<OccupancyGrid> grid_;
  std::size_t inserted_nodes_ = 0;  // nodes whose scans are in grid_
  std::size_t solutions_ = 0;       // the graph's applied solutions grid_ follows
  std::size_t rebuilds_ = 0;
  double next_rebuild_s_ = -std::numeric_limits<double>::infinity();
  std::size_t closures_sent_ = 0;
  bool trajectory_moved_ = false;  // since the last frame
};

void publish_fastslam(LiveFeed& feed, const FastSlam& filter, const Pose2& estimate,
                      double timestamp_s, const std::vector<Eigen::Vector2d>& plan,
                      const OccupancyGrid& map);

// The last frame: the job's own map, trajectory and final pose.
LiveFrame final_frame(const Trajectory& trajectory, const OccupancyGrid& map,
                      const MapExportOptions& map_export);

}  // namespace laserslam

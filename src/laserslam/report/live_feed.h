#pragma once

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What a running job shows its live page (--serve): the map so far, the pose, the particles,
// the planned path, the landmarks. The map is a copy of the estimator's grid, which costs a
// table of tile pointers (tiles are shared copy-on-write), not the cells.
struct LiveFrame {
  double timestamp_s = 0.0;
  std::optional<Pose2> pose;
  std::vector<StampedPose2> poses;  // every pose since the previous frame
  // The poses are the whole trajectory anew (a back end moved the past): the page forgets the
  // ones it had.
  bool replaces_poses = false;
  std::vector<Eigen::Vector3d> particles;  // x, y, weight
  std::vector<Eigen::Vector2d> path;       // the plan being followed
  std::vector<Eigen::Vector2d> landmarks;
  // Every loop closure so far ("loop_closure" events, as report.html draws them); empty: the
  // page keeps the ones it has.
  std::vector<ReportEvent> loop_closures;
  std::shared_ptr<const OccupancyGrid> map;  // a copy: the estimator goes on with its own
  MapExportOptions map_export;               // the thresholds the page classifies cells by
  bool final = false;                        // the job's result: the last frame
};

// The hand-over from the estimator's thread to the server's: the estimator offers a frame at
// most every `min_period_s` and never waits for the server (a frame the server is still busy
// with is simply superseded by the next), so a page watching cannot slow the estimator beyond
// building the frame (measured by bench/serve_overhead_runner.cc).
class LiveFeed {
 public:
  explicit LiveFeed(double min_period_s = 0.1);

  // Estimator side (one thread). Every pose the page should draw; kept until a frame goes (or
  // a frame that replaces the poses makes them moot).
  void record_pose(const StampedPose2& pose);
  // Whether a frame is wanted now (cheap: a clock read).
  bool due() const;
  // Hands the frame (with the recorded poses) to the server unless it is busy right now;
  // false: it was, and the frame is dropped (the recorded poses wait for the next).
  bool offer(LiveFrame frame);
  // The job's last frame (waits for the server's lock: the run is over).
  void finish(LiveFrame frame);
  // Frames offered so far (handed over or superseded): what the estimator paid for.
  std::size_t offered() const { return offered_; }
  // Whether a page is watching (an estimator may skip work only a page needs while none is).
  bool watched() const { return pages_.load(std::memory_order_relaxed) > 0; }

  // Server side: the newest frame once one is there (poses of superseded frames merged in), or
  // nullopt after `timeout`.
  std::optional<LiveFrame> wait_frame(std::chrono::milliseconds timeout);
  bool finished() const;
  // The pages connected now.
  void set_pages(std::size_t pages) { pages_.store(pages, std::memory_order_relaxed); }

 private:
  void hand_over(LiveFrame frame);  // with mutex_ held

  double min_period_s_;
  std::chrono::steady_clock::time_point last_offer_;
  std::vector<StampedPose2> recorded_;  // estimator's thread only
  std::size_t offered_ = 0;             // estimator's thread only
  std::atomic<std::size_t> pages_{0};

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<LiveFrame> pending_;
  bool finished_ = false;
};

}  // namespace laserslam

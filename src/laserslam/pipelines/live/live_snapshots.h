#pragma once

#include <filesystem>

#include "laserslam/grid/map_export.h"
#include "laserslam/pipelines/live/live_scan_feed.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

// Map snapshots of a live run: the best particle's map with its trajectory, written atomically
// to `directory`/snapshot.{pgm,yaml,png} every interval_s (0: never).
class LiveSnapshots {
 public:
  LiveSnapshots(std::filesystem::path directory, double interval_s, MapExportOptions map_export);
  // Writes a snapshot when one is due.
  void update(const Rbpf& filter);
  std::size_t written() const { return written_; }

 private:
  std::filesystem::path directory_;
  double interval_s_;
  MapExportOptions map_export_;
  double last_s_;
  std::size_t written_ = 0;
};

// The progress line of a live run.
struct LiveSlamProgress {
  std::size_t received = 0;
  std::size_t processed = 0;
  std::size_t dropped = 0;
  double map_width_m = 0.0;
  double map_height_m = 0.0;
};
LiveSlamProgress live_progress(const LiveScanFeed& feed, std::size_t processed,
                               const OccupancyGrid& grid);

}  // namespace laserslam

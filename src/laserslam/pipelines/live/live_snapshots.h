#pragma once

#include <filesystem>
#include <utility>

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

// The progress line of a live run. The map's size is measured only when a line is drawn
// (map_size_m walks the map's tiles: too much to do for every scan).
struct LiveSlamProgress {
  std::size_t received = 0;
  std::size_t processed = 0;
  std::size_t dropped = 0;
  const OccupancyGrid* map = nullptr;
};
// Width and height of the known part of the map (0 x 0 without one).
std::pair<double, double> map_size_m(const LiveSlamProgress& progress);
LiveSlamProgress live_progress(const LiveScanFeed& feed, std::size_t processed,
                               const OccupancyGrid& grid);

}  // namespace laserslam

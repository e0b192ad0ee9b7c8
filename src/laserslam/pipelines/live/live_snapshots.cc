#include "laserslam/pipelines/live/live_snapshots.h"

#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

LiveSnapshots::LiveSnapshots(std::filesystem::path directory, double interval_s,
                             MapExportOptions map_export)
    : directory_(std::move(directory)),
      interval_s_(interval_s),
      map_export_(map_export),
      last_s_(steady_seconds()) {}

void LiveSnapshots::update(const Rbpf& filter) {
  if (interval_s_ <= 0.0 || steady_seconds() - last_s_ < interval_s_) return;
  const Trajectory trajectory = filter.trajectory();
  write_map(directory_, filter.best().grid, {{&trajectory}}, map_export_, "snapshot");
  ++written_;
  last_s_ = steady_seconds();
}

LiveSlamProgress live_progress(const LiveScanFeed& feed, std::size_t processed,
                               const OccupancyGrid& grid) {
  return {feed.received(), processed, feed.dropped(), &grid};
}

std::pair<double, double> map_size_m(const LiveSlamProgress& progress) {
  if (progress.map == nullptr) return {0.0, 0.0};
  const OccupancyGrid& grid = *progress.map;
  const auto bounds = grid.known_bounds();
  if (!bounds) return {0.0, 0.0};
  return {(bounds->second.x - bounds->first.x + 1) * grid.resolution_m(),
          (bounds->second.y - bounds->first.y + 1) * grid.resolution_m()};
}

}  // namespace laserslam

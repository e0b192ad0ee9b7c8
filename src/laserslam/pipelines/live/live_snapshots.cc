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
  LiveSlamProgress now{feed.received(), processed, feed.dropped(), 0.0, 0.0};
  // known_bounds() walks the tiles: cheap next to a filter update, and only for a TTY.
  if (const auto bounds = grid.known_bounds()) {
    now.map_width_m = (bounds->second.x - bounds->first.x + 1) * grid.resolution_m();
    now.map_height_m = (bounds->second.y - bounds->first.y + 1) * grid.resolution_m();
  }
  return now;
}

}  // namespace laserslam

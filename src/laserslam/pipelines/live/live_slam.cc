#include "laserslam/pipelines/live/live_slam.h"

#include "laserslam/common/validate.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

void LiveSlamOptions::validate() const {
  require_non_negative(snapshot_interval_s, "snapshot_interval_s");
  require(queue_scans >= 1, "queue_scans", "must be >= 1");
  require_positive(flush_interval_s, "flush_interval_s");
}

LiveSlamStatistics run_live_front_end(
    DeviceSource& device, const SlamJobOptions& options, const LiveSlamOptions& live,
    const std::filesystem::path& directory, const std::filesystem::path& recording,
    const std::function<void(const LiveSlamProgress&)>& progress) {
  options.validate();
  live.validate();
  const double start = steady_seconds();
  LiveScanFeed feed(device, recording, live.queue_scans, live.flush_interval_s, live.max_scans);

  LiveSlamStatistics statistics;
  Rbpf filter(options.slam);
  LiveSnapshots snapshots(directory, live.snapshot_interval_s, options.map_export);
  while (auto arrival = feed.pop()) {
    // A live laser brings no odometry: the filter's constant-velocity prior and scan matching.
    filter.add_scan(arrival->scan, std::nullopt);
    statistics.latencies_s.push_back(host_seconds() - arrival->arrival_s);
    ++statistics.processed;
    snapshots.update(filter);
    if (progress) progress(live_progress(feed, statistics.processed, filter.best().grid));
  }
  feed.finish();
  statistics.received = feed.received();
  statistics.dropped = feed.dropped();
  statistics.snapshots = snapshots.written();
  statistics.wall_s = steady_seconds() - start;
  return statistics;
}

}  // namespace laserslam

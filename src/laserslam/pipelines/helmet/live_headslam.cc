#include "laserslam/pipelines/helmet/live_headslam.h"

#include <cstdio>

#include "laserslam/common/seconds_text.h"
#include "laserslam/common/validate.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

void LiveHeadSlamOptions::validate() const {
  validate_nested(live, "live");
  require_positive(imu_wait_s, "imu_wait_s");
}

namespace {

// The IMU side of a live helmet run: the growing log, fed to HeadSlam and copied as it comes.
class ImuFeed {
 public:
  ImuFeed(GrowingLog& log, const std::filesystem::path& copy, double flush_interval_s)
      : log_(&log), copy_(copy, flush_interval_s) {}

  // Reads until the IMU has passed `t` or `wait_s` went by; whether it has.
  bool cover(HeadSlam& slam, double t, double wait_s) {
    const double deadline = steady_seconds() + wait_s;
    while (slam.imu_end_s() < t) {
      const double left = deadline - steady_seconds();
      if (left <= 0.0) return false;
      auto measurement = log_->next(std::min(left, 0.05));
      if (!measurement) continue;
      if (const auto* sample = std::get_if<ImuSample>(&*measurement)) {
        slam.add_imu(*sample, {log_->path(), log_->line_number()});
        copy_.append(*sample);
        ++samples_;
      }
    }
    return true;
  }
  void close() { copy_.close(); }
  std::size_t samples() const { return samples_; }

 private:
  GrowingLog* log_;
  CarmenLogAppender copy_;
  std::size_t samples_ = 0;
};

}  // namespace

LiveHeadSlamStatistics run_live_headslam(
    DeviceSource& device, GrowingLog& imu, const HeadSlamOptions& options,
    const LiveHeadSlamOptions& live, const std::filesystem::path& directory,
    const std::filesystem::path& recording, const std::filesystem::path& imu_recording,
    const DeviceEventCallback& events,
    const std::function<void(const LiveSlamProgress&)>& progress) {
  live.validate();
  HeadSlamOptions head = options;
  head.skip_scans_without_imu = true;  // a gap in the IMU drops the scan, counted
  head.validate();
  const double start = steady_seconds();
  LiveScanFeed feed(device, recording, live.live.queue_scans, live.live.flush_interval_s,
                    live.live.max_scans);
  ImuFeed imu_feed(imu, imu_recording, live.live.flush_interval_s);
  HeadSlam slam(head);
  LiveSnapshots snapshots(directory, live.live.snapshot_interval_s, head.map_export);
  LiveHeadSlamStatistics statistics;
  double last_scan_s = -1e300;
  while (auto arrival = feed.pop()) {
    const double t = arrival->scan.timestamp_s;
    last_scan_s = t;
    if (!imu_feed.cover(slam, t, live.imu_wait_s)) {
      ++statistics.scans_without_imu;
      if (events) {
        events({DeviceEvent::Kind::kWarning,
                imu.path() + ": no IMU sample after the scan at t = " + seconds_text(t) +
                    " within " + seconds_text(live.imu_wait_s) + " (the IMU log ends at t = " +
                    seconds_text(slam.imu_end_s()) + "): scan dropped"});
      }
      continue;
    }
    slam.add_scan(arrival->scan, {recording.string(), 0});
    statistics.scans.latencies_s.push_back(host_seconds() - arrival->arrival_s);
    ++statistics.scans.processed;
    if (slam.filter() == nullptr) continue;
    snapshots.update(*slam.filter());
    if (progress)
      progress(live_progress(feed, statistics.scans.processed, slam.filter()->best().grid));
  }
  feed.finish();
  // Scans recorded after the last one processed still need their IMU in the copy.
  imu_feed.cover(slam, last_scan_s, live.imu_wait_s);
  imu_feed.close();
  statistics.scans.received = feed.received();
  statistics.scans.dropped = feed.dropped() + statistics.scans_without_imu;
  statistics.scans.snapshots = snapshots.written();
  statistics.scans.wall_s = steady_seconds() - start;
  statistics.imu_samples = imu_feed.samples();
  return statistics;
}

}  // namespace laserslam

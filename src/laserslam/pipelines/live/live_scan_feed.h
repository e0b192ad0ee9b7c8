#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "laserslam/devices/device_source.h"
#include "laserslam/io/carmen_log_appender.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

// A scan as it reached the host.
struct ScanArrival {
  LaserScan scan;
  double arrival_s = 0.0;  // host time (UNIX s) of its telegram's last byte
};

// What every live run (slam, headslam, navigate with --sensor) reports.
struct LiveStatistics {
  std::size_t received = 0;
  std::size_t processed = 0;
  std::size_t dropped = 0;  // received, recorded, but never taken by the estimator
  std::size_t snapshots = 0;
  // Per processed scan: host time from the arrival of its telegram's last byte to its pose.
  std::vector<double> latencies_s;
  // Per command (navigate): host time from the arrival of the newest scan the command was
  // computed on to its sending.
  std::vector<double> command_ages_s;
  double wall_s = 0.0;
};

// The reading side of a live run: the scans of a DeviceSource are read in a thread of their own
// and appended to `recording` (a CARMEN log, valid at every moment) as they arrive; the consumer
// takes them oldest first, but at most `queue_scans` wait: when a newer one comes, the oldest
// waiting one is dropped (counted; it stays in the recording). So a slow consumer works on the
// newest scans instead of falling behind. Ends with the source (stop request, end time, gave
// up) or after max_scans (0: no limit).
class LiveScanFeed {
 public:
  LiveScanFeed(DeviceSource& device, const std::filesystem::path& recording,
               std::size_t queue_scans, double flush_interval_s, std::size_t max_scans = 0);
  ~LiveScanFeed();
  LiveScanFeed(const LiveScanFeed&) = delete;
  LiveScanFeed& operator=(const LiveScanFeed&) = delete;

  // The next scan; nullopt at the end (or, with a timeout, when none came within it).
  std::optional<ScanArrival> pop();
  std::optional<ScanArrival> pop(double timeout_s);
  // The oldest waiting scan if its telegram reached the host by `host_s` (host_seconds()),
  // without waiting: the backlog of a moment, not what comes after it.
  std::optional<ScanArrival> pop_arrived_by(double host_s);
  // Another stream's measurement (odometry, IMU) into the same recording, from any thread.
  void record(const Measurement& measurement);
  // Ends the reading at the next scan (the consumer is done before the device is).
  void stop();
  // Waits for the reading thread and closes the recording.
  void finish();

  std::size_t received() const { return received_; }
  std::size_t dropped() const;
  // The reading has ended and every scan has been taken.
  bool ended() const;

 private:
  void read();
  void push(ScanArrival arrival);

  DeviceSource* device_;
  std::size_t capacity_;
  std::size_t max_scans_;
  std::mutex log_mutex_;
  CarmenLogAppender log_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<ScanArrival> queue_;
  std::size_t dropped_ = 0;
  bool closed_ = false;
  std::atomic<std::size_t> received_{0};
  std::thread reader_;
};

// The live_* keys of metrics.json: live_scans_received/processed/dropped, live_snapshots,
// live_latency_median_s/p99_s, live_wall_time_s; live_command_age_median_s/p99_s/max_s when
// commands were sent.
void set_live_metrics(Metrics& metrics, const LiveStatistics& statistics);

// Median and 99th percentile (nearest rank) of `values`; 0 when empty.
double percentile(std::vector<double> values, double fraction);

}  // namespace laserslam

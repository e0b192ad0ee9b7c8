#include "laserslam/pipelines/live/live_scan_feed.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

LiveScanFeed::LiveScanFeed(DeviceSource& device, const std::filesystem::path& recording,
                           std::size_t queue_scans, double flush_interval_s, std::size_t max_scans)
    : device_(&device),
      capacity_(std::max<std::size_t>(1, queue_scans)),
      max_scans_(max_scans),
      log_(recording, flush_interval_s),
      reader_([this] { read(); }) {}

LiveScanFeed::~LiveScanFeed() {
  // Left early (the consumer threw): end the reading now instead of waiting for the device.
  if (reader_.joinable()) stop();
  finish();
}

void LiveScanFeed::stop() { device_->set_end_time(steady_seconds()); }

void LiveScanFeed::read() {
  while (max_scans_ == 0 || received_ < max_scans_) {
    auto measurement = device_->next();
    if (!measurement) break;
    const double arrival = device_->device().last_arrival_s();
    record(*measurement);
    ++received_;
    if (auto* scan = std::get_if<LaserScan>(&*measurement)) push({std::move(*scan), arrival});
  }
  {
    std::lock_guard lock(log_mutex_);
    log_.flush();
  }
  std::lock_guard lock(mutex_);
  closed_ = true;
  ready_.notify_all();
}

void LiveScanFeed::push(ScanArrival arrival) {
  std::lock_guard lock(mutex_);
  queue_.push_back(std::move(arrival));
  while (queue_.size() > capacity_) {
    queue_.pop_front();
    ++dropped_;
  }
  ready_.notify_one();
}

void LiveScanFeed::record(const Measurement& measurement) {
  std::lock_guard lock(log_mutex_);
  log_.append(measurement);
}

std::optional<ScanArrival> LiveScanFeed::pop() {
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [this] { return !queue_.empty() || closed_; });
  if (queue_.empty()) return std::nullopt;
  ScanArrival next = std::move(queue_.front());
  queue_.pop_front();
  return next;
}

std::optional<ScanArrival> LiveScanFeed::pop(double timeout_s) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                  [this] { return !queue_.empty() || closed_; });
  if (queue_.empty()) return std::nullopt;
  ScanArrival next = std::move(queue_.front());
  queue_.pop_front();
  return next;
}

std::optional<ScanArrival> LiveScanFeed::pop_arrived_by(double host_s) {
  std::lock_guard lock(mutex_);
  if (queue_.empty() || queue_.front().arrival_s > host_s) return std::nullopt;
  ScanArrival next = std::move(queue_.front());
  queue_.pop_front();
  return next;
}

void LiveScanFeed::finish() {
  if (reader_.joinable()) reader_.join();
  std::lock_guard lock(log_mutex_);
  log_.close();
}

std::size_t LiveScanFeed::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

bool LiveScanFeed::ended() const {
  std::lock_guard lock(mutex_);
  return closed_ && queue_.empty();
}

void set_live_metrics(Metrics& metrics, const LiveStatistics& statistics) {
  metrics.set("live_scans_received", statistics.received);
  metrics.set("live_scans_processed", statistics.processed);
  metrics.set("live_scans_dropped", statistics.dropped);
  metrics.set("live_snapshots", statistics.snapshots);
  metrics.set("live_latency_median_s", percentile(statistics.latencies_s, 0.5));
  metrics.set("live_latency_p99_s", percentile(statistics.latencies_s, 0.99));
  metrics.set("live_wall_time_s", statistics.wall_s);
  const auto& ages = statistics.command_ages_s;
  if (!ages.empty()) {
    metrics.set("live_command_age_median_s", percentile(ages, 0.5));
    metrics.set("live_command_age_p99_s", percentile(ages, 0.99));
    metrics.set("live_command_age_max_s", *std::max_element(ages.begin(), ages.end()));
  }
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * values.size()));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace laserslam

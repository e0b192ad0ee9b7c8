#include "laserslam/pipelines/live_slam.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "laserslam/common/validate.h"
#include "laserslam/devices/telegram_reader.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/carmen_log_appender.h"

namespace laserslam {
namespace {

struct Arrival {
  LaserScan scan;
  double arrival_s = 0.0;  // host time of the telegram's last byte
};

// Between the reading thread and the filter: the newest scans, at most `capacity` waiting.
class ScanQueue {
 public:
  explicit ScanQueue(std::size_t capacity) : capacity_(capacity) {}
  void push(Arrival arrival) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(arrival));
    while (queue_.size() > capacity_) {
      queue_.pop_front();
      ++dropped_;
    }
    ready_.notify_one();
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }
  std::optional<Arrival> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [this] { return !queue_.empty() || closed_; });
    if (queue_.empty()) return std::nullopt;
    Arrival next = std::move(queue_.front());
    queue_.pop_front();
    return next;
  }
  std::size_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Arrival> queue_;
  std::size_t capacity_;
  std::size_t dropped_ = 0;
  bool closed_ = false;
};

void read_device(DeviceSource& device, const LiveSlamOptions& live, CarmenLogAppender& log,
                 ScanQueue& queue, std::atomic<std::size_t>& received) {
  while (live.max_scans == 0 || received < live.max_scans) {
    auto measurement = device.next();
    if (!measurement) break;
    const double arrival = device.device().last_arrival_s();
    log.append(*measurement);
    ++received;
    if (auto* scan = std::get_if<LaserScan>(&*measurement)) {
      queue.push({std::move(*scan), arrival});
    }
  }
  log.close();
  queue.close();
}

}  // namespace

void LiveSlamOptions::validate() const {
  require_non_negative(snapshot_interval_s, "snapshot_interval_s");
  require(queue_scans >= 1, "queue_scans", "must be >= 1");
  require_positive(flush_interval_s, "flush_interval_s");
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * values.size()));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

LiveSlamStatistics run_live_front_end(
    DeviceSource& device, const SlamJobOptions& options, const LiveSlamOptions& live,
    const std::filesystem::path& directory, const std::filesystem::path& recording,
    const std::function<void(const LiveSlamProgress&)>& progress) {
  options.validate();
  live.validate();
  const double start = steady_seconds();
  CarmenLogAppender log(recording, live.flush_interval_s);
  ScanQueue queue(live.queue_scans);
  std::atomic<std::size_t> received{0};
  std::thread reader([&] { read_device(device, live, log, queue, received); });

  LiveSlamStatistics statistics;
  Rbpf filter(options.slam);
  double last_snapshot = steady_seconds();
  while (auto arrival = queue.pop()) {
    // A live laser brings no odometry: the filter's constant-velocity prior and scan matching.
    filter.add_scan(arrival->scan, std::nullopt);
    statistics.latencies_s.push_back(host_seconds() - arrival->arrival_s);
    ++statistics.processed;
    const OccupancyGrid& grid = filter.best().grid;
    if (live.snapshot_interval_s > 0.0 &&
        steady_seconds() - last_snapshot >= live.snapshot_interval_s) {
      const Trajectory trajectory = filter.trajectory();
      write_map(directory, grid, {{&trajectory}}, options.map_export, "snapshot");
      ++statistics.snapshots;
      last_snapshot = steady_seconds();
    }
    if (progress) {
      // known_bounds() walks the tiles: cheap next to a filter update, and only for a TTY.
      LiveSlamProgress now{received.load(), statistics.processed, queue.dropped(), 0.0, 0.0};
      if (const auto bounds = grid.known_bounds()) {
        now.map_width_m = (bounds->second.x - bounds->first.x + 1) * grid.resolution_m();
        now.map_height_m = (bounds->second.y - bounds->first.y + 1) * grid.resolution_m();
      }
      progress(now);
    }
  }
  reader.join();
  statistics.received = received.load();
  statistics.dropped = queue.dropped();
  statistics.wall_s = steady_seconds() - start;
  return statistics;
}

}  // namespace laserslam

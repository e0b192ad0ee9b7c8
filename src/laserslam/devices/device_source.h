#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/device_options.h"
#include "laserslam/devices/laser_device.h"
#include "laserslam/devices/sensor_uri.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// The driver for `uri` (its query parameters applied to `options`), ready to start().
std::unique_ptr<LaserDevice> open_device(const SensorUri& uri, DeviceOptions options);
// `options` with the URI's query parameters set (throws ConfigError for unknown ones).
DeviceOptions apply_uri_options(const SensorUri& uri, DeviceOptions options);

struct DeviceSourceStatistics {
  std::size_t scans = 0;
  std::size_t connections = 0;      // successful starts
  std::size_t lost_links = 0;       // errors after a successful start
  std::size_t failed_attempts = 0;  // starts that failed
};

// A live device as a MeasurementSource: next() blocks until the next scan. It connects on the
// first call and, whenever the link fails, stalls or the device answers nonsense, reports it
// through the event callback, waits (back-off doubling from reconnect.initial_delay_s to
// max_delay_s) and reconnects. It ends (nullopt) when `stop` becomes true, at end_time
// (steady_seconds()), or after reconnect.max_attempts failed starts in a row (failure() says
// why). Scans never come out of order: a reconnection only leaves a gap.
class DeviceSource : public MeasurementSource {
 public:
  DeviceSource(std::unique_ptr<LaserDevice> device, ReconnectOptions reconnect,
               DeviceEventCallback events = {}, const std::atomic<bool>* stop = nullptr);
  ~DeviceSource() override;
  DeviceSource(const DeviceSource&) = delete;
  DeviceSource& operator=(const DeviceSource&) = delete;

  std::optional<Measurement> next() override;
  std::string name() const override { return device_->name(); }

  // May be called from another thread than the one reading (to end a reading thread).
  void set_end_time(double steady_s) { end_time_s_ = steady_s; }
  const std::optional<std::string>& failure() const { return failure_; }
  const DeviceSourceStatistics& statistics() const { return statistics_; }
  const LaserDevice& device() const { return *device_; }
  // Ends the scan output and logs out now (also done by the destructor).
  void close();

 private:
  bool should_end() const;
  bool connect();
  bool wait(double seconds) const;
  void report(DeviceEvent::Kind kind, const std::string& message) const;
  void lose_link(const std::string& message);

  std::unique_ptr<LaserDevice> device_;
  ReconnectOptions reconnect_;
  DeviceEventCallback events_;
  const std::atomic<bool>* stop_;
  std::atomic<double> end_time_s_{0.0};  // 0: none
  bool running_ = false;
  bool ended_ = false;
  double delay_s_;
  int failures_in_row_ = 0;
  double last_scan_s_ = 0.0;
  double last_timestamp_s_ = -1e300;
  std::optional<std::string> failure_;
  DeviceSourceStatistics statistics_;
};

}  // namespace laserslam

#include "laserslam/devices/device_source.h"

#include <algorithm>
#include <set>
#include <thread>

#include "laserslam/common/error.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/lms1xx_driver.h"
#include "laserslam/devices/lms200_driver.h"
#include "laserslam/devices/telegram_reader.h"
#include "laserslam/devices/urg_driver.h"
#include "laserslam/io/options_yaml.h"

namespace laserslam {
namespace {

// Query parameters of each scheme (the option names of its section), plus short forms.
std::string option_for(const SensorUri& uri, const std::string& key, std::string& value) {
  static const std::set<std::string> kTop = {"clock", "connect_timeout_s", "answer_timeout_s"};
  static const std::set<std::string> kLms1xx = {"format",        "poll",        "user_level",
                                                "password_hash", "range_min_m", "range_max_m"};
  static const std::set<std::string> kLms200 = {"baud",      "initial_baud",   "address",
                                                "angle_deg", "resolution_deg", "millimetres"};
  static const std::set<std::string> kUrg = {"baud", "three_char", "cluster", "sync_time"};
  if (kTop.count(key)) return key;
  if (uri.scheme == "lms1xx" && kLms1xx.count(key)) return "lms1xx." + key;
  if (uri.scheme == "lms200") {
    if (key == "units") {
      if (value != "mm" && value != "cm") throw ConfigError("--sensor", "units must be mm or cm");
      value = value == "mm" ? "true" : "false";
      return "lms200.millimetres";
    }
    if (key == "resolution") return "lms200.resolution_deg";
    if (key == "angle") return "lms200.angle_deg";
    if (kLms200.count(key)) return "lms200." + key;
  }
  if (uri.scheme == "urg") {
    if (key == "encoding") {
      if (value != "2" && value != "3") throw ConfigError("--sensor", "encoding must be 2 or 3");
      value = value == "3" ? "true" : "false";
      return "urg.three_char";
    }
    if (kUrg.count(key)) return "urg." + key;
  }
  throw ConfigError("--sensor",
                    "unknown parameter '" + key + "' for " + uri.scheme + " in '" + uri.text + "'");
}

}  // namespace

DeviceOptions apply_uri_options(const SensorUri& uri, DeviceOptions options) {
  for (const auto& [key, raw] : uri.query) {
    std::string value = raw;
    const std::string option = option_for(uri, key, value);
    set_option(options, option + "=" + value);
  }
  options.validate();
  return options;
}

std::unique_ptr<LaserDevice> open_device(const SensorUri& uri, DeviceOptions options) {
  options = apply_uri_options(uri, options);
  const double timeout = options.connect_timeout_s;
  if (uri.scheme == "lms1xx") {
    return std::make_unique<Lms1xxDriver>(
        [uri, timeout] { return connect_tcp(uri.host, uri.port, timeout); }, options, uri.text);
  }
  if (uri.scheme == "lms200") {
    return std::make_unique<Lms200Driver>(uri.path, options, uri.text);
  }
  if (uri.is_serial()) {
    const int baud = options.urg.baud;
    return std::make_unique<UrgDriver>(
        [uri, baud]() -> std::unique_ptr<ByteStream> {
          return std::make_unique<SerialPort>(uri.path, baud);
        },
        options, uri.text);
  }
  return std::make_unique<UrgDriver>(
      [uri, timeout] { return connect_tcp(uri.host, uri.port, timeout); }, options, uri.text);
}

DeviceSource::DeviceSource(std::unique_ptr<LaserDevice> device, ReconnectOptions reconnect,
                           DeviceEventCallback events, const std::atomic<bool>* stop)
    : device_(std::move(device)),
      reconnect_(reconnect),
      events_(std::move(events)),
      stop_(stop),
      delay_s_(reconnect.initial_delay_s) {
  device_->set_event_callback(events_);
}

DeviceSource::~DeviceSource() { close(); }

void DeviceSource::close() {
  if (running_) device_->stop();
  running_ = false;
}

void DeviceSource::report(DeviceEvent::Kind kind, const std::string& message) const {
  if (events_) events_({kind, message});
}

bool DeviceSource::should_end() const {
  return (stop_ && stop_->load()) || (end_time_s_ > 0.0 && steady_seconds() >= end_time_s_);
}

// Sleeps in short steps so that a stop request or the end time is noticed; false if it came.
bool DeviceSource::wait(double seconds) const {
  const double until = steady_seconds() + seconds;
  while (steady_seconds() < until) {
    if (should_end()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return !should_end();
}

bool DeviceSource::connect() {
  while (!should_end()) {
    try {
      device_->start();
      running_ = true;
      ++statistics_.connections;
      failures_in_row_ = 0;
      delay_s_ = reconnect_.initial_delay_s;
      last_scan_s_ = steady_seconds();
      const DeviceInfo& info = device_->info();
      report(DeviceEvent::Kind::kConnected,
             device_->name() + ": connected" +
                 (info.firmware.empty() ? "" : ", firmware " + info.firmware));
      return true;
    } catch (const std::exception& error) {
      device_->stop();
      ++statistics_.failed_attempts;
      ++failures_in_row_;
      if (reconnect_.max_attempts > 0 && failures_in_row_ >= reconnect_.max_attempts) {
        failure_ = std::string(error.what()) + " (gave up after " +
                   std::to_string(failures_in_row_) + " attempts)";
        report(DeviceEvent::Kind::kGaveUp, *failure_);
        return false;
      }
      char delay[32];
      std::snprintf(delay, sizeof(delay), "%.2g", delay_s_);
      report(DeviceEvent::Kind::kReconnecting,
             std::string(error.what()) + "; retrying in " + delay + " s");
      if (!wait(delay_s_)) return false;
      delay_s_ = std::min(delay_s_ * 2.0, reconnect_.max_delay_s);
    }
  }
  return false;
}

void DeviceSource::lose_link(const std::string& message) {
  ++statistics_.lost_links;
  report(DeviceEvent::Kind::kDisconnected, message + "; reconnecting");
  device_->stop();
  running_ = false;
  wait(delay_s_);
}

std::optional<Measurement> DeviceSource::next() {
  while (!ended_) {
    if (should_end() || (!running_ && !connect())) break;
    try {
      if (auto scan = device_->next_scan(0.05)) {
        last_scan_s_ = steady_seconds();
        // A device restarted during a reconnection starts its clock again: keep time moving.
        if (scan->timestamp_s <= last_timestamp_s_) continue;
        last_timestamp_s_ = scan->timestamp_s;
        ++statistics_.scans;
        return Measurement(std::move(*scan));
      }
      const double stall = std::max(reconnect_.stall_timeout_s, 10.0 * device_->scan_period_s());
      if (steady_seconds() - last_scan_s_ > stall) {
        lose_link(device_->name() + ": no scan for " + std::to_string(stall).substr(0, 4) + " s");
      }
    } catch (const std::exception& error) {
      lose_link(error.what());
    }
  }
  ended_ = true;
  close();
  return std::nullopt;
}

}  // namespace laserslam

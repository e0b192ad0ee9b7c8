#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// What a driver learnt from the device's start-up answers (firmware, model, serial, ranges).
struct DeviceInfo {
  std::string model;
  std::string firmware;
  std::string serial;
  std::map<std::string, std::string> details;  // protocol-specific answers, by their names
};

// Something a user should hear about; the library never prints, the CLI does.
struct DeviceEvent {
  enum class Kind { kConnected, kWarning, kDisconnected, kReconnecting, kGaveUp };
  Kind kind = Kind::kWarning;
  std::string message;
};
using DeviceEventCallback = std::function<void(const DeviceEvent&)>;

// A laser scanner speaking its own protocol over a ByteStream: LMS1xx (CoLa), LMS200, URG/UST
// (SCIP 2.0). start() connects and configures it and starts the scan output; next_scan() hands
// out the scans in order; stop() ends the output and logs out. Errors of the link throw
// DeviceError, broken answers ProtocolError; a DeviceSource turns both into reconnections.
class LaserDevice {
 public:
  virtual ~LaserDevice() = default;
  virtual void start() = 0;
  // The next scan, or nullopt when none arrived within timeout_s.
  virtual std::optional<LaserScan> next_scan(double timeout_s) = 0;
  // Best effort (the link may be gone): stops the output, logs out, closes. Never throws.
  virtual void stop() noexcept = 0;
  virtual const DeviceInfo& info() const = 0;
  // The device's nominal scan period (s), known after start(): for stall detection.
  virtual double scan_period_s() const = 0;
  // Host time (UNIX s) at which the last scan's last byte arrived (for latency measurements).
  virtual double last_arrival_s() const = 0;
  virtual std::string name() const = 0;
  // Where problems that do not stop the device go (skipped bytes, bad checksums, refused
  // optional commands).
  void set_event_callback(DeviceEventCallback callback) { events_ = std::move(callback); }

 protected:
  void warn(const std::string& message) const {
    if (events_) events_({DeviceEvent::Kind::kWarning, name() + ": " + message});
  }

 private:
  DeviceEventCallback events_;
};

}  // namespace laserslam

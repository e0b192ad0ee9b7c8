#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/laser_device.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam::testing {

// Scans with known ranges: beam b of scan i reads 1 + ((i * 7 + b) % 500) / 100 m, every 17th
// beam (shifted by i) a no-return. `rate_hz` apart from t = 100 s.
class KnownScanSource : public MeasurementSource {
 public:
  KnownScanSource(std::size_t scans, double rate_hz, double angle_min_deg, double increment_deg,
                  std::size_t beams, double range_max_m = 20.0);
  std::optional<Measurement> next() override;
  std::string name() const override { return "known scans"; }
  static float range(std::size_t scan, std::size_t beam);
  static bool is_no_return(std::size_t scan, std::size_t beam);
  LaserScan scan(std::size_t index) const;

 private:
  std::size_t scans_;
  double rate_hz_;
  double angle_min_rad_;
  double increment_rad_;
  std::size_t beams_;
  double range_max_m_;
  std::size_t next_ = 0;
};

// Up to `count` scans from a started device (20 s at most).
std::vector<LaserScan> collect_scans(LaserDevice& device, std::size_t count);

// An EmulatorServer on a loopback port (or a pseudo-terminal) in a thread of its own.
class RunningEmulator {
 public:
  RunningEmulator(std::unique_ptr<DeviceProtocol> protocol,
                  std::unique_ptr<MeasurementSource> scans, EmulatorOptions options,
                  bool pseudo_terminal = false);
  ~RunningEmulator();
  int port() const { return listener_ ? listener_->port() : 0; }
  const std::string& tty() const { return tty_; }
  void stop();
  const EmulatorServer& server() const { return *server_; }
  DeviceProtocol& protocol() { return *protocol_; }

 private:
  std::unique_ptr<DeviceProtocol> protocol_;
  std::unique_ptr<MeasurementSource> scans_;
  std::unique_ptr<EmulatorServer> server_;
  std::unique_ptr<TcpListener> listener_;
  std::unique_ptr<PseudoTerminal> pty_;
  std::unique_ptr<FdStream> master_;
  std::string tty_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace laserslam::testing

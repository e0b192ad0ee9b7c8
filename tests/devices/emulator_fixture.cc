#include "emulator_fixture.h"

#include <numbers>

#include "laserslam/devices/telegram_reader.h"

namespace laserslam::testing {

KnownScanSource::KnownScanSource(std::size_t scans, double rate_hz, double angle_min_deg,
                                 double increment_deg, std::size_t beams, double range_max_m)
    : scans_(scans),
      rate_hz_(rate_hz),
      angle_min_rad_(angle_min_deg * std::numbers::pi / 180.0),
      increment_rad_(increment_deg * std::numbers::pi / 180.0),
      beams_(beams),
      range_max_m_(range_max_m) {}

float KnownScanSource::range(std::size_t scan, std::size_t beam) {
  return 1.0f + static_cast<float>((scan * 7 + beam) % 500) / 100.0f;
}

bool KnownScanSource::is_no_return(std::size_t scan, std::size_t beam) {
  return (beam + scan) % 17 == 0;
}

LaserScan KnownScanSource::scan(std::size_t index) const {
  LaserScan s;
  s.timestamp_s = 100.0 + static_cast<double>(index) / rate_hz_;
  s.angle_min_rad = angle_min_rad_;
  s.angle_increment_rad = increment_rad_;
  s.range_min_m = 0.0;
  s.range_max_m = range_max_m_;
  for (std::size_t b = 0; b < beams_; ++b) {
    s.ranges_m.push_back(is_no_return(index, b) ? 0.0f : range(index, b));  // 0: a no-return
  }
  return s;
}

std::optional<Measurement> KnownScanSource::next() {
  if (next_ >= scans_) return std::nullopt;
  return Measurement(scan(next_++));
}

std::vector<LaserScan> collect_scans(LaserDevice& device, std::size_t count) {
  std::vector<LaserScan> scans;
  const double deadline = steady_seconds() + 20.0;
  while (scans.size() < count && steady_seconds() < deadline) {
    if (auto scan = device.next_scan(0.2)) scans.push_back(*scan);
  }
  return scans;
}

RunningEmulator::RunningEmulator(std::unique_ptr<DeviceProtocol> protocol,
                                 std::unique_ptr<MeasurementSource> scans, EmulatorOptions options,
                                 bool pseudo_terminal)
    : protocol_(std::move(protocol)), scans_(std::move(scans)) {
  server_ = std::make_unique<EmulatorServer>(*protocol_, *scans_, options);
  if (pseudo_terminal) {
    pty_ = std::make_unique<PseudoTerminal>();
    tty_ = pty_->slave_path();
    master_ = pty_->take_master();
    thread_ = std::thread([this] { server_->serve_stream(*master_, stop_); });
  } else {
    listener_ = std::make_unique<TcpListener>(0);
    thread_ = std::thread([this] { server_->serve_tcp(*listener_, stop_); });
  }
}

RunningEmulator::~RunningEmulator() { stop(); }

void RunningEmulator::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace laserslam::testing

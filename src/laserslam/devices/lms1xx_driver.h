#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/byte_stream.h"
#include "laserslam/devices/cola_commands.h"
#include "laserslam/devices/device_clock.h"
#include "laserslam/devices/device_options.h"
#include "laserslam/devices/laser_device.h"
#include "laserslam/devices/lmd_scandata.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

using StreamFactory = std::function<std::unique_ptr<ByteStream>()>;

// SICK LMS1xx / LMS5xx / TiM over TCP (port 2111) in CoLa-B or CoLa-A. start(): log in
// (SetAccessMode), read FirmwareVersion, SCdevicestate and LMPoutputRange, LMCstartmeas, log
// out with Run, then sEN LMDscandata 1 (or poll with sRN LMDscandata). stop(): sEN LMDscandata
// 0, log in, LMCstopmeas, Run (log out). Answers a device refuses with sFA are warnings for the
// optional reads and errors for the rest.
class Lms1xxDriver : public LaserDevice {
 public:
  Lms1xxDriver(StreamFactory connect, DeviceOptions options, std::string name);

  void start() override;
  std::optional<LaserScan> next_scan(double timeout_s) override;
  void stop() noexcept override;
  const DeviceInfo& info() const override { return info_; }
  double scan_period_s() const override { return scan_period_s_; }
  double last_arrival_s() const override { return last_arrival_s_; }
  std::string name() const override { return name_; }

  // The last LMDscandata as decoded (counters, device times, channels), for tests and tools.
  const std::optional<LmdScanData>& last_telegram() const { return last_telegram_; }

 private:
  // Sends a request and returns the payload of its answer (skipping scans and events that
  // arrive meanwhile). nullopt when the device answered sFA (message in `refusal`).
  std::optional<std::vector<std::uint8_t>> transact(const std::vector<std::uint8_t>& request,
                                                    double timeout_s, std::string* refusal);
  std::vector<std::uint8_t> require_answer(const std::vector<std::uint8_t>& request);
  void read_optional_state();
  void send(const std::vector<std::uint8_t>& payload);
  LaserScan to_scan(const LmdScanData& telegram, double arrival_s);

  StreamFactory connect_;
  DeviceOptions options_;
  ColaFormat format_;
  std::string name_;
  std::unique_ptr<ByteStream> stream_;
  std::unique_ptr<TelegramReader> reader_;
  DeviceInfo info_;
  DeviceClock clock_;
  CounterUnwrapper scan_time_{32};
  CounterUnwrapper send_time_{32};
  std::optional<LmdScanData> last_telegram_;
  double scan_period_s_ = 0.02;
  double last_arrival_s_ = 0.0;
  bool poll_pending_ = false;
};

}  // namespace laserslam

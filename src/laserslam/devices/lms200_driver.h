#pragma once

#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/device_options.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/laser_device.h"
#include "laserslam/devices/lms200_messages.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

// SICK LMS200 on a serial port (RS-232/RS-422, or a pseudo-terminal). start(): find the LMS at
// the target rate or at its power-on rate and switch it (20h 40h..48h), installation mode
// (20h 00h "SICK_LMS"), read the configuration and write the unit (74h/77h), set the variant
// (3Bh: 180° or 100° at 1°/0.5°/0.25°), then continuous output (20h 24h). stop(): output on
// request only (20h 25h) and back to the power-on rate.
class Lms200Driver : public LaserDevice {
 public:
  Lms200Driver(std::string path, DeviceOptions options, std::string name);

  void start() override;
  std::optional<LaserScan> next_scan(double timeout_s) override;
  void stop() noexcept override;
  const DeviceInfo& info() const override { return info_; }
  double scan_period_s() const override { return scan_period_s_; }
  double last_arrival_s() const override { return last_arrival_s_; }
  std::string name() const override { return name_; }

 private:
  // Sends a request and returns the data of its answer (ACK skipped). Throws on NAK/timeout.
  Lms200Telegram transact(const std::vector<std::uint8_t>& body, double timeout_s);
  void switch_rate();
  void set_units();
  void set_variant();
  void expect_mode_accepted(std::uint8_t mode);

  std::string path_;
  DeviceOptions options_;
  std::string name_;
  std::unique_ptr<SerialPort> port_;
  std::unique_ptr<TelegramReader> reader_;
  DeviceInfo info_;
  double scan_period_s_ = 1.0 / 37.5;
  double last_arrival_s_ = 0.0;
  double first_arrival_s_ = 0.0;
};

}  // namespace laserslam

#pragma once

#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/device_clock.h"
#include "laserslam/devices/device_options.h"
#include "laserslam/devices/laser_device.h"
#include "laserslam/devices/lms1xx_driver.h"
#include "laserslam/devices/scip_protocol.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

// The geometry a URG/UST reports with PP (SCIP 2.0 §8.12).
struct UrgParameters {
  std::string model;
  int min_range_mm = 20;
  int max_range_mm = 5600;
  int steps_per_revolution = 1024;  // ARES
  int first_step = 44;              // AMIN
  int last_step = 725;              // AMAX
  int front_step = 384;             // AFRT
  int motor_rpm = 600;              // SCAN
};
UrgParameters parse_urg_parameters(const ScipMessage& pp_answer);

// A Hokuyo URG (serial/USB) or UST (TCP, port 10940) speaking SCIP 2.0. start(): QT (stop what
// runs), SCIP2.0, VV, PP, II, time adjustment (TM0, TM1 ×3, TM2: SCIP 2.0 §8.6) to seed the
// clock mapping, BM (laser on), MD/MS over AMIN..AMAX. stop(): QT.
class UrgDriver : public LaserDevice {
 public:
  UrgDriver(StreamFactory connect, DeviceOptions options, std::string name);

  void start() override;
  std::optional<LaserScan> next_scan(double timeout_s) override;
  void stop() noexcept override;
  const DeviceInfo& info() const override { return info_; }
  double scan_period_s() const override { return scan_period_s_; }
  double last_arrival_s() const override { return last_arrival_s_; }
  std::string name() const override { return name_; }
  const UrgParameters& parameters() const { return parameters_; }

 private:
  ScipMessage transact(const std::string& command, double timeout_s);
  void synchronise_time();
  LaserScan to_scan(const ScipScan& scan, double arrival_s);

  StreamFactory connect_;
  DeviceOptions options_;
  std::string name_;
  std::unique_ptr<ByteStream> stream_;
  std::unique_ptr<TelegramReader> reader_;
  DeviceInfo info_;
  UrgParameters parameters_;
  DeviceClock clock_;
  CounterUnwrapper stamp_{24};
  double scan_period_s_ = 0.1;
  double last_arrival_s_ = 0.0;
};

}  // namespace laserslam

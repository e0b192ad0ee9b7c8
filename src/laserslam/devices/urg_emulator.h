#pragma once

#include <optional>
#include <set>
#include <string>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/scip_protocol.h"
#include "laserslam/devices/urg_driver.h"

namespace laserslam {

struct UrgEmulatorOptions {
  UrgParameters parameters;  // PP's answer (default: the URG-04LX's)
  std::string vendor = "Hokuyo Automatic Co.,Ltd.";
  std::string product = "SOKUIKI Sensor URG-04LX";
  std::string firmware = "3.1.00(18/Jan./2007)";
  std::string serial = "H0614967";
  std::uint32_t clock_start_ms = 0;        // the time stamp counter at device time 0
  std::set<std::string> unknown_commands;  // answered 0E although normally known
};

// The URG-04LX's (and UST-10LX's) side of SCIP 2.0: SCIP2.0, VV, PP, II, BM, QT, RS, TM0/1/2,
// MD/MS (continuous, with the remaining-scan count), GD/GS (the newest scan); anything else
// gets status 0E (§9 "undefined command"). Steps map to the served scan by their angles
// ((step - AFRT) · 360°/ARES, §5).
class UrgEmulator : public DeviceProtocol {
 public:
  explicit UrgEmulator(UrgEmulatorOptions options = urg_04lx());

  FrameMatch find_request(std::span<const std::uint8_t> bytes) const override;
  std::vector<std::uint8_t> answer(std::span<const std::uint8_t> request) override;
  bool streaming() const override { return streaming_; }
  std::vector<std::uint8_t> scan_telegram(const LaserScan& scan, double device_s) override;
  void set_latest_scan(const LaserScan& scan, double device_s) override;
  bool is_poll(std::span<const std::uint8_t> request) const override;
  // The scan goes out after the rotation it was measured in (the driver's assumption, too).
  double sweep_delay_s() const override { return 60.0 / options_.parameters.motor_rpm; }
  void corrupt(std::vector<std::uint8_t>& telegram) const override;
  std::vector<std::uint8_t> garbage() const override;
  void new_session() override;

  // The range values of the steps a request covers, from a scan.
  std::vector<std::uint32_t> step_ranges(const LaserScan& scan,
                                         const ScipScanRequest& request) const;
  std::uint32_t device_clock_ms(double device_s) const;

  // URG-04LX / UST-10LX (PP values of the data sheets).
  static UrgEmulatorOptions urg_04lx();
  static UrgEmulatorOptions ust_10lx();

 private:
  std::string answer_line(const std::string& line);
  std::string scan_answer(const std::string& line);
  std::string time_answer(const std::string& line);

  UrgEmulatorOptions options_;
  bool laser_on_ = false;
  bool time_adjust_ = false;
  bool streaming_ = false;
  ScipScanRequest stream_request_;
  int remaining_scans_ = 0;
  int skipped_ = 0;
  std::optional<LaserScan> latest_;
  double latest_device_s_ = 0.0;
  double now_device_s_ = 0.0;
};

}  // namespace laserslam

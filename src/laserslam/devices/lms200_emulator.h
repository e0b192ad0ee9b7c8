#pragma once

#include <optional>
#include <set>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/lms200_messages.h"

namespace laserslam {

struct Lms200EmulatorOptions {
  int power_on_baud = 9600;
  std::set<std::uint8_t> unknown_commands;  // answered NAK although normally known
};

// The LMS200's side of its serial protocol (telegram listing 8007954): ACK then the answer to
// 20h (modes, line rates, installation mode with "SICK_LMS"), 31h, 3Ah, 3Bh (variants 100°/180°
// at 1°/0.5°/0.25°), 74h/77h (configuration, the unit byte); NAK to what it does not know.
// Scans become B0h telegrams at the chosen variant and unit; the line is paced at its rate.
class Lms200Emulator : public DeviceProtocol {
 public:
  explicit Lms200Emulator(Lms200EmulatorOptions options = {});

  FrameMatch find_request(std::span<const std::uint8_t> bytes) const override;
  std::vector<std::uint8_t> answer(std::span<const std::uint8_t> request) override;
  bool streaming() const override { return streaming_; }
  std::vector<std::uint8_t> scan_telegram(const LaserScan& scan, double device_s) override;
  void set_latest_scan(const LaserScan& scan, double device_s) override;
  int line_baud() const override { return baud_; }
  void corrupt(std::vector<std::uint8_t>& telegram) const override;
  std::vector<std::uint8_t> garbage() const override;

  int angle_deg() const { return angle_deg_; }
  int resolution_1e2deg() const { return resolution_1e2deg_; }
  bool millimetres() const { return configuration_[lms200::kUnitsByte] == 1; }

  // The B0h data of a scan at the current variant and unit.
  std::vector<std::uint8_t> measured_values(const LaserScan& scan) const;

 private:
  std::vector<std::uint8_t> answer_body(const Lms200Telegram& request);
  std::vector<std::uint8_t> mode_answer(const Lms200Telegram& request);

  Lms200EmulatorOptions options_;
  int baud_;
  bool installation_mode_ = false;
  bool streaming_ = false;
  int angle_deg_ = 180;
  int resolution_1e2deg_ = 50;
  std::vector<std::uint8_t> configuration_;
};

}  // namespace laserslam

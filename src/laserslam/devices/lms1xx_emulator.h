#pragma once

#include <optional>
#include <set>
#include <string>

#include "laserslam/devices/cola_telegram.h"
#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/lmd_scandata.h"

namespace laserslam {

struct Lms1xxEmulatorOptions {
  ColaFormat format = ColaFormat::kBinary;
  std::string firmware = "V1.80.2  ";  // as the LMS111 of the capture answers (padded to 9)
  std::uint32_t serial_number = 18090362;
  std::uint32_t password_hash = 0xF4724744;  // "Authorized client" (level 3)
  std::set<std::string> unknown_commands;    // answered sFA although normally known
};

// The LMS1xx's side of CoLa (Telegram Listing 8014631): log-in (levels 2 and 3), FirmwareVersion,
// SCdevicestate, LMPoutputRange (the served scans' sector), LMCstartmeas/LMCstopmeas, Run,
// sEN LMDscandata, polls with sRN LMDscandata; anything else gets sFA. Scans become
// LMDscandata telegrams with DIST1 (mm, scale 1), and RSSI1 when the scan has intensities.
class Lms1xxEmulator : public DeviceProtocol {
 public:
  explicit Lms1xxEmulator(Lms1xxEmulatorOptions options = {});

  FrameMatch find_request(std::span<const std::uint8_t> bytes) const override;
  std::vector<std::uint8_t> answer(std::span<const std::uint8_t> request) override;
  bool streaming() const override { return streaming_; }
  std::vector<std::uint8_t> scan_telegram(const LaserScan& scan, double device_s) override;
  void set_latest_scan(const LaserScan& scan, double device_s) override;
  void new_session() override;
  bool is_poll(std::span<const std::uint8_t> request) const override;
  // The telegram leaves once the 270° sector of the 360° rotation is swept.
  double sweep_delay_s() const override { return 0.75 / scan_frequency_hz_; }
  void corrupt(std::vector<std::uint8_t>& telegram) const override;
  std::vector<std::uint8_t> garbage() const override;

  // The telegram contents of a scan (shared by streaming and polls).
  LmdScanData telegram_of(const LaserScan& scan, double device_s);

 private:
  std::vector<std::uint8_t> answer_payload(const std::string& type, const std::string& name,
                                           ColaReader& arguments);

  Lms1xxEmulatorOptions options_;
  int user_level_ = 0;
  bool measuring_ = true;
  bool streaming_ = false;
  std::uint16_t telegram_counter_ = 0;
  std::uint16_t scan_counter_ = 0;
  std::optional<LaserScan> latest_;
  double latest_device_s_ = 0.0;
  // The sector of the served scans (SICK angles), known once a scan was seen.
  std::int32_t start_angle_1e4deg_ = -450000;
  std::uint16_t step_1e4deg_ = 5000;
  std::size_t beams_ = 541;
  double scan_frequency_hz_ = 50.0;
};

}  // namespace laserslam

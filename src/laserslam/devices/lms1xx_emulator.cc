#include "laserslam/devices/lms1xx_emulator.h"

#include <cmath>
#include <numbers>

#include "laserslam/devices/cola_commands.h"
#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::uint16_t kUnknownMethod = 2;  // sFA codes (Telegram Listing, error table)
constexpr std::uint16_t kUnknownVariable = 3;
constexpr std::uint16_t kAccessDenied = 1;
constexpr std::uint16_t kUnknownCommand = 12;
constexpr std::uint32_t kMaintenancePasswordHash = 0xB21ACE26;  // level 2

}  // namespace

Lms1xxEmulator::Lms1xxEmulator(Lms1xxEmulatorOptions options) : options_(std::move(options)) {}

FrameMatch Lms1xxEmulator::find_request(std::span<const std::uint8_t> bytes) const {
  return options_.format == ColaFormat::kBinary ? find_cola_b_frame(bytes)
                                                : find_cola_a_frame(bytes);
}

void Lms1xxEmulator::new_session() {
  // A TCP reconnection ends the log-in and the event subscription; measuring goes on.
  user_level_ = 0;
  streaming_ = false;
}

bool Lms1xxEmulator::is_poll(std::span<const std::uint8_t> request) const {
  try {
    const ColaHeader header =
        parse_cola_header(cola_frame_payload(options_.format, request), options_.format);
    return header.type == "sRN" && header.name == "LMDscandata";
  } catch (const ProtocolError&) {
    return false;
  }
}

void Lms1xxEmulator::set_latest_scan(const LaserScan& scan, double device_s) {
  latest_ = scan;
  latest_device_s_ = device_s;
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  start_angle_1e4deg_ = static_cast<std::int32_t>(
      std::lround((scan.angle_min_rad * kRadToDeg - kSickAngleToScanFrameDeg) * 1e4));
  step_1e4deg_ =
      static_cast<std::uint16_t>(std::lround(scan.angle_increment_rad * kRadToDeg * 1e4));
  beams_ = scan.size();
}

LmdScanData Lms1xxEmulator::telegram_of(const LaserScan& scan, double device_s) {
  set_latest_scan(scan, device_s);
  LmdScanData t;
  t.device_number = 1;
  t.serial_number = options_.serial_number;
  t.telegram_counter = ++telegram_counter_;
  t.scan_counter = ++scan_counter_;
  t.time_since_startup_us = static_cast<std::uint32_t>(std::llround(device_s * 1e6));
  t.time_of_transmission_us =
      static_cast<std::uint32_t>(std::llround((device_s + sweep_delay_s()) * 1e6));
  t.scan_frequency_1e2hz = static_cast<std::uint32_t>(std::lround(scan_frequency_hz_ * 100.0));
  t.measurement_frequency_1e2hz =
      static_cast<std::uint32_t>(std::lround(scan.size() * scan_frequency_hz_ / 100.0 / 0.75));
  LmdChannel distance;
  distance.content = "DIST1";
  distance.start_angle_1e4deg = start_angle_1e4deg_;
  distance.angular_step_1e4deg = step_1e4deg_;
  distance.values.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    // No echo is 0 on the wire; hits in whole mm (scale factor 1).
    const double millimetres = scan.is_hit(i) ? std::round(scan.ranges_m[i] * 1000.0) : 0.0;
    distance.values.push_back(static_cast<std::uint16_t>(std::clamp(millimetres, 0.0, 65535.0)));
  }
  t.channels_16bit.push_back(std::move(distance));
  if (scan.intensities.size() == scan.size()) {
    LmdChannel rssi = t.channels_16bit.front();
    rssi.content = "RSSI1";
    for (std::size_t i = 0; i < scan.size(); ++i) {
      rssi.values[i] = static_cast<std::uint16_t>(std::clamp<float>(scan.intensities[i], 0, 255));
    }
    t.channels_8bit.push_back(std::move(rssi));
  }
  return t;
}

std::vector<std::uint8_t> Lms1xxEmulator::scan_telegram(const LaserScan& scan, double device_s) {
  return encode_cola_frame(options_.format,
                           encode_lmd_scandata(telegram_of(scan, device_s), options_.format));
}

std::vector<std::uint8_t> Lms1xxEmulator::answer_payload(const std::string& type,
                                                         const std::string& name,
                                                         ColaReader& arguments) {
  const ColaFormat f = options_.format;
  const std::string answer_type = cola_answer_type(type);
  if (options_.unknown_commands.count(name)) {
    return cola_error_answer(f, type == "sMN" ? kUnknownMethod : kUnknownVariable);
  }
  if (type == "sMN" && name == "SetAccessMode") {
    const int level = arguments.u8();
    const std::uint32_t hash = arguments.u32();
    const bool ok = (level == 3 && hash == options_.password_hash) ||
                    (level == 2 && hash == kMaintenancePasswordHash);
    if (ok) user_level_ = level;
    return ColaWriter(f, answer_type, name).u8(ok ? 1 : 0).payload();
  }
  if (type == "sRN" && name == "FirmwareVersion") {
    return ColaWriter(f, answer_type, name).flex_string(options_.firmware).payload();
  }
  if (type == "sRN" && name == "SCdevicestate") {
    return ColaWriter(f, answer_type, name).u8(1).payload();  // ready
  }
  if (type == "sRN" && name == "LMPoutputRange") {
    const auto stop = static_cast<std::int32_t>(
        start_angle_1e4deg_ + static_cast<std::int32_t>(beams_ - 1) * step_1e4deg_);
    return ColaWriter(f, answer_type, name)
        .u16(1)
        .u32(step_1e4deg_)
        .i32(start_angle_1e4deg_)
        .i32(stop)
        .payload();
  }
  if (type == "sMN" && (name == "LMCstartmeas" || name == "LMCstopmeas")) {
    if (user_level_ < 2) return cola_error_answer(f, kAccessDenied);
    measuring_ = name == "LMCstartmeas";
    return ColaWriter(f, answer_type, name).u8(0).payload();
  }
  if (type == "sMN" && name == "Run") {
    user_level_ = 0;
    return ColaWriter(f, answer_type, name).u8(1).payload();
  }
  if (type == "sEN" && name == "LMDscandata") {
    streaming_ = arguments.u8() != 0;
    return ColaWriter(f, answer_type, name).u8(streaming_ ? 1 : 0).payload();
  }
  if (type == "sRN" && name == "LMDscandata") {
    if (!latest_) return cola_error_answer(f, kUnknownVariable);
    return encode_lmd_scandata(telegram_of(*latest_, latest_device_s_), f, "sRA");
  }
  if (type == "sMN") return cola_error_answer(f, kUnknownMethod);
  if (type == "sRN" || type == "sWN" || type == "sEN")
    return cola_error_answer(f, kUnknownVariable);
  return cola_error_answer(f, kUnknownCommand);
}

std::vector<std::uint8_t> Lms1xxEmulator::answer(std::span<const std::uint8_t> request) {
  const ColaFormat f = options_.format;
  std::vector<std::uint8_t> payload;
  try {
    ColaReader reader(cola_frame_payload(f, request), f);
    const std::string type = reader.word();
    const std::string name = reader.at_end() ? std::string() : reader.word();
    payload = answer_payload(type, name, reader);
  } catch (const ProtocolError&) {
    payload = cola_error_answer(f, kUnknownCommand);  // arguments missing or not numbers
  }
  return encode_cola_frame(f, payload);
}

void Lms1xxEmulator::corrupt(std::vector<std::uint8_t>& telegram) const {
  // CoLa-B: the checksum byte; CoLa-A has none, so a data byte becomes STX (a torn frame).
  if (options_.format == ColaFormat::kBinary) {
    telegram.back() ^= 0xFF;
  } else if (telegram.size() > 2) {
    telegram[telegram.size() / 2] = 0x02;
  }
}

std::vector<std::uint8_t> Lms1xxEmulator::garbage() const {
  return {'n', 'o', 'i', 's', 'e', 0x00, 0xFF, 0x7E, 0x03, 0x01};
}

}  // namespace laserslam

#include "laserslam/devices/lms200_emulator.h"

#include <cmath>
#include <numbers>
#include <string_view>

#include "laserslam/devices/device_error.h"
#include "laserslam/devices/scan_resampling.h"

namespace laserslam {
namespace {

constexpr std::uint8_t kStatusOk = 0x10;  // the status byte an LMS200 sends when all is well
constexpr std::size_t kConfigurationBytes = 32;

}  // namespace

Lms200Emulator::Lms200Emulator(Lms200EmulatorOptions options)
    : options_(std::move(options)),
      baud_(options_.power_on_baud),
      configuration_(kConfigurationBytes, 0) {
  configuration_[lms200::kUnitsByte] = 0;  // cm after power-on, as delivered
}

FrameMatch Lms200Emulator::find_request(std::span<const std::uint8_t> bytes) const {
  return find_lms200_frame(bytes);
}

void Lms200Emulator::set_latest_scan(const LaserScan& /*scan*/, double /*device_s*/) {}

std::vector<std::uint8_t> Lms200Emulator::mode_answer(const Lms200Telegram& request) {
  if (request.data.empty()) return {};
  const std::uint8_t mode = request.data[0];
  std::uint8_t result = 0;  // 0 success, 1 not possible, 2 wrong password
  if (mode == lms200::kModeInstallation) {
    const std::string_view password(reinterpret_cast<const char*>(request.data.data()) + 1,
                                    request.data.size() - 1);
    result = password == "SICK_LMS" ? 0 : 2;
    installation_mode_ = result == 0;
  } else if (mode == lms200::kModeContinuous) {
    streaming_ = true;
    installation_mode_ = false;
  } else if (mode == lms200::kModeOnRequest) {
    streaming_ = false;
  } else if (const auto rate = lms200_mode_baud(mode)) {
    baud_ = *rate;  // the answer still goes out at the old rate on a real line
  } else {
    result = 1;
  }
  return {lms200::answer_to(lms200::kChangeMode), result};
}

std::vector<std::uint8_t> Lms200Emulator::answer_body(const Lms200Telegram& request) {
  switch (request.command) {
    case lms200::kChangeMode:
      return mode_answer(request);
    case lms200::kRequestStatus: {
      std::vector<std::uint8_t> body = {lms200::answer_to(request.command)};
      constexpr std::string_view kVersion = "V02.30 ";
      body.insert(body.end(), kVersion.begin(), kVersion.end());
      return body;
    }
    case 0x3A: {
      std::vector<std::uint8_t> body = {0xBA};
      constexpr std::string_view kType = "LMS200;30106";
      body.insert(body.end(), kType.begin(), kType.end());
      return body;
    }
    case lms200::kChangeVariant: {
      if (request.data.size() < 4) return {};
      const int angle = request.data[0] | (request.data[1] << 8);
      const int resolution = request.data[2] | (request.data[3] << 8);
      const bool ok = (angle == 180 && (resolution == 100 || resolution == 50)) ||
                      (angle == 100 && (resolution == 100 || resolution == 50 || resolution == 25));
      if (ok) {
        angle_deg_ = angle;
        resolution_1e2deg_ = resolution;
      }
      return {lms200::answer_to(request.command),
              static_cast<std::uint8_t>(ok ? 1 : 0),
              static_cast<std::uint8_t>(angle_deg_),
              static_cast<std::uint8_t>(angle_deg_ >> 8),
              static_cast<std::uint8_t>(resolution_1e2deg_),
              static_cast<std::uint8_t>(resolution_1e2deg_ >> 8)};
    }
    case lms200::kRequestConfiguration: {
      std::vector<std::uint8_t> body = {lms200::answer_to(request.command)};
      body.insert(body.end(), configuration_.begin(), configuration_.end());
      return body;
    }
    case lms200::kConfigure: {
      const bool ok = installation_mode_ && request.data.size() == kConfigurationBytes;
      if (ok) configuration_ = request.data;
      std::vector<std::uint8_t> body = {lms200::answer_to(request.command),
                                        static_cast<std::uint8_t>(ok ? 1 : 0)};
      body.insert(body.end(), configuration_.begin(), configuration_.end());
      return body;
    }
    default:
      return {};
  }
}

std::vector<std::uint8_t> Lms200Emulator::answer(std::span<const std::uint8_t> request) {
  if (request.size() == 1) return {};  // a stray ACK/NAK byte
  Lms200Telegram telegram;
  try {
    telegram = parse_lms200_telegram(request, false);
  } catch (const ProtocolError&) {
    return {kLms200Nak};
  }
  std::vector<std::uint8_t> body;
  if (!options_.unknown_commands.count(telegram.command)) body = answer_body(telegram);
  if (body.empty()) return {kLms200Nak};
  body.push_back(kStatusOk);
  std::vector<std::uint8_t> bytes = {kLms200Ack};
  const auto answer = encode_lms200_telegram(kLms200HostAddress, body);
  bytes.insert(bytes.end(), answer.begin(), answer.end());
  return bytes;
}

std::vector<std::uint8_t> Lms200Emulator::measured_values(const LaserScan& scan) const {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  const double unit_m = millimetres() ? 0.001 : 0.01;
  Lms200Scan values;
  values.millimetres = millimetres();
  const int count = angle_deg_ * 100 / resolution_1e2deg_ + 1;
  for (int k = 0; k < count; ++k) {
    const double angle = (-angle_deg_ / 2.0 + k * resolution_1e2deg_ / 100.0) * kDegToRad;
    const long beam = nearest_beam(scan, angle);
    std::uint16_t value = 0x1FFF;  // no echo (an error code, >= 1FF7h)
    if (beam >= 0 && scan.is_hit(static_cast<std::size_t>(beam))) {
      value = static_cast<std::uint16_t>(
          std::min<long>(std::lround(scan.ranges_m[static_cast<std::size_t>(beam)] / unit_m),
                         lms200::kFirstErrorValue - 1));
    }
    values.values.push_back(value);
  }
  return encode_lms200_measured_values(values);
}

std::vector<std::uint8_t> Lms200Emulator::scan_telegram(const LaserScan& scan,
                                                        double /*device_s*/) {
  std::vector<std::uint8_t> body = {lms200::kMeasuredValues};
  const std::vector<std::uint8_t> data = measured_values(scan);
  body.insert(body.end(), data.begin(), data.end());
  body.push_back(kStatusOk);
  return encode_lms200_telegram(kLms200HostAddress, body);
}

void Lms200Emulator::corrupt(std::vector<std::uint8_t>& telegram) const {
  telegram.back() ^= 0x5A;  // the CRC's high byte
}

std::vector<std::uint8_t> Lms200Emulator::garbage() const {
  return {0x55, 0xAA, 0x00, 0x13, 0x37, 0xFF};
}

}  // namespace laserslam

#include "laserslam/devices/lms200_messages.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::array<std::pair<int, std::uint8_t>, 4> kBaudModes = {
    {{38400, 0x40}, {19200, 0x41}, {9600, 0x42}, {500000, 0x48}}};

}  // namespace

std::optional<std::uint8_t> lms200_baud_mode(int baud) {
  for (const auto& [rate, mode] : kBaudModes) {
    if (rate == baud) return mode;
  }
  return std::nullopt;
}

std::optional<int> lms200_mode_baud(std::uint8_t mode) {
  for (const auto& [rate, candidate] : kBaudModes) {
    if (candidate == mode) return rate;
  }
  return std::nullopt;
}

std::vector<std::uint8_t> lms200_mode_request(std::uint8_t mode) {
  std::vector<std::uint8_t> body;
  body.reserve(10);
  body.push_back(lms200::kChangeMode);
  body.push_back(mode);
  if (mode == lms200::kModeInstallation) {
    constexpr std::string_view kPassword = "SICK_LMS";  // the factory password
    for (const char c : kPassword) body.push_back(static_cast<std::uint8_t>(c));
  }
  return body;
}

std::vector<std::uint8_t> lms200_variant_request(int angle_deg, int resolution_1e2deg) {
  return {lms200::kChangeVariant, static_cast<std::uint8_t>(angle_deg),
          static_cast<std::uint8_t>(angle_deg >> 8), static_cast<std::uint8_t>(resolution_1e2deg),
          static_cast<std::uint8_t>(resolution_1e2deg >> 8)};
}

Lms200Scan parse_lms200_measured_values(std::span<const std::uint8_t> data) {
  if (data.size() < 2) throw ProtocolError("LMS200 B0h: no value count");
  const std::uint16_t word = static_cast<std::uint16_t>(data[0] | (data[1] << 8));
  const std::size_t count = word & 0x03FF;
  const unsigned unit = word >> 14;
  if (unit > 1) throw ProtocolError("LMS200 B0h: unit code " + std::to_string(unit));
  // The values may be followed by a scan index (real-time indices on); never by fewer bytes.
  if (data.size() < 2 + 2 * count) {
    throw ProtocolError("LMS200 B0h: " + std::to_string(count) + " values announced, " +
                        std::to_string((data.size() - 2) / 2) + " sent");
  }
  Lms200Scan scan;
  scan.millimetres = unit == 1;
  scan.values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    scan.values.push_back(
        static_cast<std::uint16_t>((data[2 + 2 * i] | (data[3 + 2 * i] << 8)) & 0x1FFF));
  }
  return scan;
}

std::vector<std::uint8_t> encode_lms200_measured_values(const Lms200Scan& scan) {
  const auto word =
      static_cast<std::uint16_t>((scan.values.size() & 0x03FF) | (scan.millimetres ? 0x4000 : 0));
  std::vector<std::uint8_t> data;
  data.reserve(2 + 2 * scan.values.size());
  data.push_back(static_cast<std::uint8_t>(word));
  data.push_back(static_cast<std::uint8_t>(word >> 8));
  for (const std::uint16_t value : scan.values) {
    data.push_back(static_cast<std::uint8_t>(value));
    data.push_back(static_cast<std::uint8_t>(value >> 8));
  }
  return data;
}

LaserScan laser_scan_from_lms200(const Lms200Scan& scan, int angle_deg) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  if (scan.values.size() < 2) throw ProtocolError("LMS200 B0h: fewer than 2 values");
  LaserScan out;
  out.sensor = "lms200";
  const double step_deg = angle_deg / static_cast<double>(scan.values.size() - 1);
  out.angle_min_rad = -angle_deg / 2.0 * kDegToRad;
  out.angle_increment_rad = step_deg * kDegToRad;
  const double metres_per_unit = scan.millimetres ? 0.001 : 0.01;
  out.range_min_m = 0.0;
  out.range_max_m = (lms200::kFirstErrorValue - 1) * metres_per_unit + metres_per_unit;
  out.ranges_m.reserve(scan.values.size());
  for (const std::uint16_t value : scan.values) {
    out.ranges_m.push_back(
        value >= lms200::kFirstErrorValue ? 0.0f : static_cast<float>(value * metres_per_unit));
  }
  return out;
}

}  // namespace laserslam

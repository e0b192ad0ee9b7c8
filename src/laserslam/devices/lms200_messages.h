#pragma once

// The LMS200 telegrams the driver and emulator use (LMS2xx telegram listing 8007954):
//  20h "Change operating mode" (answer A0h): 00h installation mode (password "SICK_LMS"),
//      24h continuous output of all measured values, 25h output on request only (the end of
//      continuous output), 40h/41h/42h/48h line rate 38400/19200/9600/500000 baud.
//  3Bh "Change LMS variant" (answer BBh): scanning angle (100 or 180 deg) and angular
//      resolution (25, 50, 100 in 1/100 deg), both 16 bits low byte first.
//  74h "Request LMS configuration" (answer F4h) and 77h "Configure LMS" (answer F7h): the
//      configuration block; its byte 6 is the measured-value unit (0 cm, 1 mm).
//  31h "Request status" (answer B1h).
//  B0h "Measured values": a 16-bit word (bits 0-9 the number of values, bits 14-15 the unit:
//      00 cm, 01 mm), then one 16-bit word per value whose low 13 bits are the distance in the
//      8 m (mm) / 80 m (cm) modes; 1FF7h and above are error codes (no valid echo).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "laserslam/devices/lms200_telegram.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

namespace lms200 {
inline constexpr std::uint8_t kChangeMode = 0x20;
inline constexpr std::uint8_t kRequestStatus = 0x31;
inline constexpr std::uint8_t kChangeVariant = 0x3B;
inline constexpr std::uint8_t kRequestConfiguration = 0x74;
inline constexpr std::uint8_t kConfigure = 0x77;
inline constexpr std::uint8_t kMeasuredValues = 0xB0;
inline constexpr std::uint8_t kModeInstallation = 0x00;
inline constexpr std::uint8_t kModeContinuous = 0x24;
inline constexpr std::uint8_t kModeOnRequest = 0x25;
inline constexpr std::size_t kUnitsByte = 6;  // of the configuration block
inline constexpr std::uint16_t kFirstErrorValue = 0x1FF7;
// The answer to a request is the request's command with bit 7 set.
constexpr std::uint8_t answer_to(std::uint8_t command) {
  return static_cast<std::uint8_t>(command | 0x80);
}
}  // namespace lms200

// The mode byte of a line rate; nullopt for a rate the LMS200 has not.
std::optional<std::uint8_t> lms200_baud_mode(int baud);
std::optional<int> lms200_mode_baud(std::uint8_t mode);

// Request bodies (command + data).
std::vector<std::uint8_t> lms200_mode_request(std::uint8_t mode);  // adds the password for 00h
std::vector<std::uint8_t> lms200_variant_request(int angle_deg, int resolution_1e2deg);

struct Lms200Scan {
  bool millimetres = true;
  std::vector<std::uint16_t> values;  // 13-bit distances (errors kept as they came)
};

// Fuzz entry point: the data of a B0h answer.
Lms200Scan parse_lms200_measured_values(std::span<const std::uint8_t> data);
std::vector<std::uint8_t> encode_lms200_measured_values(const Lms200Scan& scan);

// The values of a B0h answer as a LaserScan of `angle_deg` (100 or 180), laser frame (the
// LMS's 90° straight ahead, so the first value is at -angle/2). Error codes are no-returns.
LaserScan laser_scan_from_lms200(const Lms200Scan& scan, int angle_deg);

}  // namespace laserslam

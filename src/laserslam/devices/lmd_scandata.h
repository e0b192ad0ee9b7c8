#pragma once

// The LMDscandata telegram of the SICK LMS1xx/LMS5xx/TiM (Telegram Listing 8014631, section
// "Measured value output: sRN/sSN LMDscandata", the table "Telegram structure: sRA/sSN
// LMDscandata"): the header with counters and device time stamps, the scan and measurement
// frequencies, encoders, the 16-bit and 8-bit output channels (DIST1, RSSI1, ...), and the
// optional position, name, comment, time and event blocks.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "laserslam/devices/cola_telegram.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

struct LmdChannel {
  std::string content;        // DIST1..DIST5, RSSI1..RSSI5 (5 characters)
  float scale_factor = 1.0f;  // value = raw * scale_factor + scale_offset
  float scale_offset = 0.0f;
  std::int32_t start_angle_1e4deg = 0;    // SICK's angle of the first value, 1/10000 deg
  std::uint16_t angular_step_1e4deg = 0;  // 1/10000 deg
  std::vector<std::uint16_t> values;      // 8-bit channels widened
};

struct LmdTime {
  std::uint16_t year = 1970;
  std::uint8_t month = 1, day = 1, hour = 0, minute = 0, second = 0;
  std::uint32_t microsecond = 0;
};

struct LmdScanData {
  std::uint16_t version = 1;
  std::uint16_t device_number = 0;
  std::uint32_t serial_number = 0;
  std::uint16_t device_status = 0;  // two bytes: 0 0 = ok
  std::uint16_t telegram_counter = 0;
  std::uint16_t scan_counter = 0;
  std::uint32_t time_since_startup_us = 0;    // at the scan's first value (its zero index)
  std::uint32_t time_of_transmission_us = 0;  // when the scan went to the output buffer
  std::uint16_t digital_inputs = 0;
  std::uint16_t digital_outputs = 0;
  std::uint16_t reserved = 0;
  std::uint32_t scan_frequency_1e2hz = 0;                         // 1/100 Hz: 5000 = 50 Hz
  std::uint32_t measurement_frequency_1e2hz = 0;                  // beams per second / 100
  std::vector<std::pair<std::uint32_t, std::uint16_t>> encoders;  // position (ticks), speed
  std::vector<LmdChannel> channels_16bit;
  std::vector<LmdChannel> channels_8bit;
  std::optional<std::string> device_name;
  std::optional<std::string> comment;
  std::optional<LmdTime> time;

  const LmdChannel* channel(const std::string& content) const;
  double scan_frequency_hz() const { return scan_frequency_1e2hz / 100.0; }
};

// Parses the payload of an sRA/sSN LMDscandata telegram ("sSN LMDscandata ..."); throws
// ProtocolError on anything malformed. A fuzz entry point.
LmdScanData parse_lmd_scandata(std::span<const std::uint8_t> payload, ColaFormat format);
// The payload for `scan` ("sSN LMDscandata ...", or sRA when answering a poll).
std::vector<std::uint8_t> encode_lmd_scandata(const LmdScanData& scan, ColaFormat format,
                                              const std::string& type = "sSN");

// SICK counts angles counter-clockwise from the scanner's right (LMS1xx: -45° .. 225°, 90° is
// straight ahead); the scan frame's x axis is straight ahead, so scan angle = SICK angle - 90°.
constexpr double kSickAngleToScanFrameDeg = -90.0;

struct LmdScanGeometry {
  double range_min_m = 0.5;
  double range_max_m = 20.0;
};

// The DIST1 channel as a LaserScan in the laser frame (ranges in m, raw 0 = no echo stays a
// no-return), RSSI1 as intensities when it has one value per beam. Throws ProtocolError when
// the telegram has no DIST1. The time stamp is left for the caller.
LaserScan laser_scan_from_lmd(const LmdScanData& scan, const LmdScanGeometry& geometry);

}  // namespace laserslam

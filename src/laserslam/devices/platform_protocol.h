#pragma once

// laserslam's platform channel (docs/devices.md, "The platform channel"): how a navigator drives
// a mobile platform's motor controller and hears its odometry. The wheelchair's real controller
// sat on its own bus; the emulator (`laserslam sim --serve lms1xx --platform-port P`) speaks this
// instead. ASCII lines over TCP, each ending in LF, fields separated by one space, numbers in
// the C locale (shortest round-trip form):
//   platform -> client, on connection:
//     HELLO laserslam-platform 1 MODE PERIOD_S CLOCK     MODE lockstep|realtime, CLOCK host|device
//   client -> platform:
//     VEL SPEED_MPS TURN_RATE_RADPS                      the command for the next control cycle
//   platform -> client, every control cycle, before the scan of the same moment goes out:
//     ODOM T_S X_M Y_M THETA_RAD SPEED_MPS TURN_RATE_RADPS   wheel odometry (odometry frame)
//     TRUTH T_S X_M Y_M THETA_RAD COLLISIONS PATH_LENGTH_M   the exact pose (a simulator's only)
//   platform -> client, when a line made no sense:
//     ERR TEXT
// T_S is on the clock of the HELLO: `device` (s since the first scan, the scanner's own clock:
// what a driver with ?clock=device reports) or `host` (UNIX s).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "laserslam/devices/device_options.h"
#include "laserslam/devices/telegram_reader.h"
#include "laserslam/geometry/pose2.h"
#include "laserslam/sensors/odometry.h"

namespace laserslam {

struct PlatformHello {
  bool lock_step = false;  // one control cycle per command, or the platform's own rate
  double control_period_s = 0.1;
  ScanClock clock = ScanClock::kDevice;
};

struct VelocityCommand {
  double speed_mps = 0.0;
  double turn_rate_radps = 0.0;
};

// ODOM is the platform's wheel odometry (sensors/odometry.h): pose in the odometry frame, the
// measured speed and turn rate.
struct PlatformTruth {
  double timestamp_s = 0.0;
  Pose2 pose;
  std::size_t collisions = 0;  // since the start: the platform touched an object and stopped
  double path_length_m = 0.0;
};

struct PlatformError {
  std::string text;
};

using PlatformMessage =
    std::variant<PlatformHello, VelocityCommand, Odometry, PlatformTruth, PlatformError>;

// One line, LF included.
std::string encode_platform_message(const PlatformMessage& message);
// One line without its LF (a trailing CR is allowed). Fuzz entry point; throws ProtocolError.
PlatformMessage parse_platform_message(std::string_view line);
// A line up to its LF (fuzz entry point); more than 512 bytes without one are corrupt.
FrameMatch find_platform_line(std::span<const std::uint8_t> bytes);

}  // namespace laserslam

#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/device_options.h"
#include "laserslam/geometry/pose2.h"
#include "laserslam/sim/scenario_options.h"

namespace laserslam {

// `laserslam sim --serve DEVICE`: a scenario's scans served in a device's own protocol.
struct DeviceEmulationOptions {
  std::string device;  // lms1xx, lms200, urg
  int port = -1;       // TCP port (-1: the device's own, 2111 / 10940; 0: any free one)
  bool pseudo_terminal = false;
  EmulatorOptions emulator;
  // The streams beside the scanner, stamped on `clock` (host: UNIX s, as a logger on this
  // machine would; device: s since the first scan, what a driver with ?clock=device reports):
  std::string imu_log;         // the scenario's IMU samples appended to this CARMEN log when due
  int platform_port = -1;      // >= 0: the robot is driven over the platform channel on this port
  bool lock_step = false;      // the platform moves one control cycle per command (clock: device)
  std::optional<Pose2> start;  // of the driven robot (default: the scenario's route start)
  ScanClock clock = ScanClock::kHost;
};

// Where the served streams are: the scanner's URI and the platform channel's (when driven).
struct ServedEndpoints {
  std::string device_uri;    // lms1xx://127.0.0.1:PORT, urg:///dev/pts/N, ...
  std::string platform_uri;  // tcp://127.0.0.1:PORT, or empty
};

// The scenario with the device's laser: lms1xx the SICK LMS100 at 50 Hz, lms200 the LMS200
// at 37.5 Hz (0.5°; its serial line lets fewer through), urg the scenario's Hokuyo (URG-04LX
// or UST-10LX) or else the URG-04LX. A mower scans all the time (as its scanner streams).
// The mount and everything else stay.
ScenarioOptions scenario_for_device(ScenarioOptions options, const std::string& device);

// The device's protocol for a scenario laser.
std::unique_ptr<DeviceProtocol> make_device_protocol(const std::string& device,
                                                     const LaserModelOptions& laser);

// Serves the scenario until `stop` or its end: the scripted run, or with platform_port the
// robot under a navigator's commands (CommandedRobot). `ready` gets the endpoints once a
// driver can connect. Throws ConfigError for an unknown device, a transport it has not (an
// LMS200 over TCP), a platform for a scenario without a robot or an IMU log without an IMU.
EmulatorStatistics serve_scenario(const ScenarioOptions& scenario,
                                  const DeviceEmulationOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const ServedEndpoints&)>& ready);

}  // namespace laserslam

#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/sim/scenario_options.h"

namespace laserslam {

// `laserslam sim --serve DEVICE`: a scenario's scans served in a device's own protocol.
struct DeviceEmulationOptions {
  std::string device;  // lms1xx, lms200, urg
  int port = -1;       // TCP port (-1: the device's own, 2111 / 10940; 0: any free one)
  bool pseudo_terminal = false;
  EmulatorOptions emulator;
};

// The scenario with the device's laser: lms1xx the SICK LMS100 at 50 Hz, lms200 the LMS200
// at 37.5 Hz (0.5°; its serial line lets fewer through), urg the scenario's Hokuyo (URG-04LX
// or UST-10LX) or else the URG-04LX. The mount and everything else stay.
ScenarioOptions scenario_for_device(ScenarioOptions options, const std::string& device);

// The device's protocol for a scenario laser.
std::unique_ptr<DeviceProtocol> make_device_protocol(const std::string& device,
                                                     const LaserModelOptions& laser);

// Serves the scenario until `stop` or its end. `ready` gets the URI a driver connects to
// (lms1xx://127.0.0.1:PORT, lms200:///dev/pts/N, ...) once it can. Throws ConfigError for an
// unknown device or a transport it has not (an LMS200 over TCP).
EmulatorStatistics serve_scenario(const ScenarioOptions& scenario,
                                  const DeviceEmulationOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const std::string&)>& ready);

}  // namespace laserslam

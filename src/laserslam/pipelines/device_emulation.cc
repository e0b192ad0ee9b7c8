#include "laserslam/pipelines/device_emulation.h"

#include "laserslam/common/error.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/lms1xx_emulator.h"
#include "laserslam/devices/lms200_emulator.h"
#include "laserslam/devices/urg_emulator.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {

ScenarioOptions scenario_for_device(ScenarioOptions options, const std::string& device) {
  if (device == "lms1xx") {
    options.laser = sick_lms100();
  } else if (device == "lms200") {
    options.laser = sick_lms200();
    options.laser.scan_rate_hz = 37.5;  // 75 Hz rotation, two interlaced for 0.5°
  } else if (device == "urg") {
    if (options.laser.model != "hokuyo-urg-04lx" && options.laser.model != "hokuyo-ust-10lx") {
      options.laser = hokuyo_urg_04lx();
    }
    options.laser.scan_rate_hz = options.laser.model == "hokuyo-ust-10lx" ? 40.0 : 10.0;
  } else {
    throw ConfigError("--serve", "unknown device '" + device + "' (known: lms1xx, lms200, urg)");
  }
  return options;
}

std::unique_ptr<DeviceProtocol> make_device_protocol(const std::string& device,
                                                     const LaserModelOptions& laser) {
  if (device == "lms1xx") return std::make_unique<Lms1xxEmulator>();
  if (device == "lms200") return std::make_unique<Lms200Emulator>();
  if (device == "urg") {
    return std::make_unique<UrgEmulator>(
        laser.model == "hokuyo-ust-10lx" ? UrgEmulator::ust_10lx() : UrgEmulator::urg_04lx());
  }
  throw ConfigError("--serve", "unknown device '" + device + "' (known: lms1xx, lms200, urg)");
}

EmulatorStatistics serve_scenario(const ScenarioOptions& scenario,
                                  const DeviceEmulationOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const std::string&)>& ready) {
  const bool serial =
      options.pseudo_terminal || options.device == "lms200" ||
      (options.device == "urg" && options.port < 0 && scenario.laser.model != "hokuyo-ust-10lx");
  if (options.device == "lms200" && options.port >= 0) {
    throw ConfigError("--port", "the LMS200 is a serial device: serve it with --pty");
  }
  if (options.device == "lms1xx" && options.pseudo_terminal) {
    throw ConfigError("--pty", "the LMS1xx talks TCP: serve it with --port");
  }
  ScenarioRun run = make_scenario(scenario);
  const auto protocol = make_device_protocol(options.device, scenario.laser);
  EmulatorServer server(*protocol, *run.simulation, options.emulator);
  server.prepare();
  if (serial) {
    PseudoTerminal pty;
    auto master = pty.take_master();
    ready(options.device + "://" + pty.slave_path());
    server.serve_stream(*master, stop);
  } else {
    const int port = options.port >= 0 ? options.port : (options.device == "urg" ? 10940 : 2111);
    TcpListener listener(port);
    ready(options.device + "://127.0.0.1:" + std::to_string(listener.port()));
    server.serve_tcp(listener, stop);
  }
  return server.statistics();
}

}  // namespace laserslam

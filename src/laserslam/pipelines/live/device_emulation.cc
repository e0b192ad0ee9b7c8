#include "laserslam/pipelines/live/device_emulation.h"

#include "laserslam/common/error.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/lms1xx_emulator.h"
#include "laserslam/devices/lms200_emulator.h"
#include "laserslam/devices/urg_emulator.h"
#include "laserslam/io/carmen_log_appender.h"
#include "laserslam/pipelines/live/commanded_robot.h"
#include "laserslam/sim/scenarios.h"
#include "laserslam/sim/worlds.h"

namespace laserslam {

ScenarioOptions scenario_for_device(ScenarioOptions options, const std::string& device) {
  if (device == "lms1xx") {
    options.laser = sick_lms100();
  } else if (device == "lms200") {
    options.laser = sick_lms200();
    options.laser.scan_rate_hz = 37.5;  // 75 Hz rotation, two interlaced for 0.5°
    // The scanner streams whatever the mower does; the lawn's own scans are only those at its
    // scan points, seconds apart while it drives, which a driver takes for a stalled device.
    options.mower.scan_continuously = true;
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

namespace {

void check_transport(const ScenarioOptions& scenario, const DeviceEmulationOptions& options) {
  if (options.device == "lms200" && options.port >= 0) {
    throw ConfigError("--port", "the LMS200 is a serial device: serve it with --pty");
  }
  if (options.device == "lms1xx" && options.pseudo_terminal) {
    throw ConfigError("--pty", "the LMS1xx talks TCP: serve it with --port");
  }
  if (options.platform_port >= 0 && scenario.platform != Platform::kRobot) {
    throw ConfigError("--platform-port",
                      "'" + scenario.scenario + "' has no robot to drive (try wheelchair-outdoor)");
  }
  if (options.lock_step && options.platform_port < 0) {
    throw ConfigError("--lock-step", "needs --platform-port (the platform is what steps)");
  }
  if (!options.imu_log.empty() && !scenario.imu.enabled) {
    throw ConfigError("--imu-log", "'" + scenario.scenario + "' has no IMU");
  }
}

// What the device serves from: the scenario's scripted run, or the robot under commands.
struct ServedSource {
  ScenarioRun run;
  std::unique_ptr<PlatformServer> platform;
  std::unique_ptr<CommandedRobot> robot;
  MeasurementSource& source() {
    return robot ? static_cast<MeasurementSource&>(*robot) : *run.simulation;
  }
};

ServedSource make_source(const ScenarioOptions& scenario, const DeviceEmulationOptions& options) {
  ServedSource served{make_scenario(scenario), nullptr, nullptr};
  if (options.platform_port < 0) return served;
  const ScanClock clock = options.lock_step ? ScanClock::kDevice : options.clock;
  served.platform = std::make_unique<PlatformServer>(
      options.platform_port,
      PlatformHello{options.lock_step, 1.0 / scenario.laser.scan_rate_hz, clock});
  const Pose2 start = options.start.value_or(Pose2(urban_loop().front(), 0.0));
  served.robot = std::make_unique<CommandedRobot>(
      std::make_unique<RobotSimulation>(served.run.world, robot_simulation_options(scenario), start,
                                        scenario.start_time_s),
      *served.platform, CommandedRobotOptions{options.lock_step, 0.5, clock});
  return served;
}

}  // namespace

EmulatorStatistics serve_scenario(const ScenarioOptions& scenario,
                                  const DeviceEmulationOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const ServedEndpoints&)>& ready) {
  check_transport(scenario, options);
  const bool serial =
      options.pseudo_terminal || options.device == "lms200" ||
      (options.device == "urg" && options.port < 0 && scenario.laser.model != "hokuyo-ust-10lx");
  ServedSource served = make_source(scenario, options);
  const auto protocol = make_device_protocol(options.device, scenario.laser);
  EmulatorServer server(*protocol, served.source(), options.emulator);
  std::optional<CarmenLogAppender> imu_log;
  if (!options.imu_log.empty()) imu_log.emplace(options.imu_log, 0.0);  // every sample at once
  CommandedRobot* robot = served.robot.get();
  if (robot != nullptr && options.lock_step) server.set_pacing([robot] { return robot->ready(); });
  server.set_tap([&](const Measurement& measurement, const DeviceMoment& moment) {
    if (robot != nullptr) robot->report(measurement, moment);
    if (const auto* sample = std::get_if<ImuSample>(&measurement); sample && imu_log) {
      ImuSample stamped = *sample;
      stamped.timestamp_s = options.clock == ScanClock::kDevice ? moment.device_s : moment.host_s;
      imu_log->append(stamped);
    }
  });
  server.prepare();
  ServedEndpoints endpoints;
  if (served.platform)
    endpoints.platform_uri = "tcp://127.0.0.1:" + std::to_string(served.platform->port());
  if (serial) {
    PseudoTerminal pty;
    auto master = pty.take_master();
    endpoints.device_uri = options.device + "://" + pty.slave_path();
    ready(endpoints);
    server.serve_stream(*master, stop);
  } else {
    const int port = options.port >= 0 ? options.port : (options.device == "urg" ? 10940 : 2111);
    TcpListener listener(port);
    endpoints.device_uri = options.device + "://127.0.0.1:" + std::to_string(listener.port());
    ready(endpoints);
    server.serve_tcp(listener, stop);
  }
  return server.statistics();
}

}  // namespace laserslam

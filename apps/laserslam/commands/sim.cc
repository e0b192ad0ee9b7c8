// laserslam scenarios: the built-in simulated scenarios.
// laserslam sim --scenario NAME --out DIR [--seed N]: run one and write its logs and truth.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <numbers>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/io/yaml_file.h"
#include "laserslam/pipelines/live/device_emulation.h"
#include "laserslam/sim/scenario_writer.h"
#include "laserslam/sim/scenarios.h"
#include "live.h"

namespace laserslam::cli {
namespace {

struct SimArguments {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 1;
  std::string laser;
  std::string config_file;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool print_options = false;
  // --serve: the scans in a device's protocol instead of files.
  DeviceEmulationOptions serve;
  std::vector<std::string> faults;
  std::vector<double> start;  // of the driven robot: X,Y,HEADING_DEG
  std::string clock = "host";
};

// `sim --serve`: runs until the scenario ends or SIGINT; prints the URI to connect to first.
void serve(const SimArguments& arguments, const ScenarioOptions& scenario_options) {
  DeviceEmulationOptions serve_options = arguments.serve;
  for (const auto& assignment : arguments.faults)
    set_option(serve_options.emulator.faults, assignment);
  serve_options.emulator.validate();
  if (arguments.clock != "host" && arguments.clock != "device") {
    throw ConfigError("--clock", "'" + arguments.clock + "' is neither host nor device");
  }
  serve_options.clock = arguments.clock == "device" ? ScanClock::kDevice : ScanClock::kHost;
  if (!arguments.start.empty()) {
    serve_options.start = Pose2(arguments.start[0], arguments.start[1],
                                arguments.start[2] * std::numbers::pi / 180.0);
  }
  ScenarioOptions scenario = scenario_for_device(scenario_options, serve_options.device);
  // In lock-step a scan is a control cycle of the scenario, not a sweep of the real device.
  if (serve_options.lock_step) scenario.laser.scan_rate_hz = scenario_options.laser.scan_rate_hz;
  const std::atomic<bool>& stop = install_stop_signals();
  const EmulatorStatistics statistics =
      serve_scenario(scenario, serve_options, stop, [&](const ServedEndpoints& endpoints) {
        std::printf("serving %s as %s at %s\n", scenario.scenario.c_str(),
                    serve_options.device.c_str(), endpoints.device_uri.c_str());
        if (!endpoints.platform_uri.empty()) {
          std::printf("platform channel (%s) at %s\n",
                      serve_options.lock_step ? "lock-step" : "real time",
                      endpoints.platform_uri.c_str());
        }
        std::fflush(stdout);
      });
  if (!arguments.quiet) {
    std::printf("%zu scans sent to %zu connections\n", statistics.scans_sent, statistics.sessions);
  }
}

std::string presets_text() {
  std::string text;
  for (const auto& name : laser_model_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// --laser: the scenario's laser replaced by a preset, keeping the scenario's scan rate (e.g. the
// wheelchair logs at its control-cycle rate).
void apply_laser_preset(const std::string& name, ScenarioOptions& options) {
  const auto preset = laser_model_preset(name);
  if (!preset) {
    throw ConfigError("--laser", "unknown laser '" + name + "' (known: " + presets_text() + ")");
  }
  const double rate = options.laser.scan_rate_hz;
  options.laser = *preset;
  options.laser.scan_rate_hz = rate;
}

// A --config file is either a plain options file or a scenario.yaml (its `options` section).
void load_config(const std::string& path, ScenarioOptions& options) {
  YAML::Node root = load_yaml_file(path);
  if (root.IsNull()) return;
  if (root.IsMap() && root["options"]) {
    if (root["scenario"] && root["scenario"].IsScalar() &&
        root["scenario"].Scalar() != options.scenario) {
      throw ConfigError("--config", path + " describes scenario '" + root["scenario"].Scalar() +
                                        "', not '" + options.scenario + "'");
    }
    root = root["options"];
  }
  apply_options_yaml(root, options, path);
}

// The --serve options: the device emulator and the streams beside it (docs/devices.md).
void add_serve_options(CLI::App& command, SimArguments& arguments) {
  command.add_option("--serve", arguments.serve.device,
                     "Serve the scans live in a device's protocol instead: lms1xx (TCP), lms200 "
                     "(pseudo-terminal), urg (pseudo-terminal; UST over TCP)");
  command.add_option("--port", arguments.serve.port,
                     "TCP port for --serve (default the device's: 2111, 10940; 0 any free)");
  command.add_flag("--pty", arguments.serve.pseudo_terminal,
                   "Serve on a pseudo-terminal (a serial device)");
  command.add_option("--time-scale", arguments.serve.emulator.time_scale,
                     "Serve this many times faster than the device (default 1)");
  command.add_option("--imu-log", arguments.serve.imu_log,
                     "With --serve: append the scenario's IMU samples to this CARMEN log as they "
                     "fall due (an IMU logger beside the scanner; for headslam --sensor --imu)");
  command.add_option("--platform-port", arguments.serve.platform_port,
                     "With --serve: drive the robot by the velocity commands of a navigator on "
                     "this TCP port (the platform channel, docs/devices.md; 0: any free port)");
  command.add_flag("--lock-step", arguments.serve.lock_step,
                   "With --platform-port: one control cycle per command, in simulated time");
  command
      .add_option("--start", arguments.start,
                  "With --platform-port: where the robot starts, X,Y,HEADING_DEG (default: the "
                  "scenario's route start)")
      ->delimiter(',')
      ->expected(3);
  command.add_option("--clock", arguments.clock,
                     "Time stamps of the IMU log and the platform channel: host (UNIX s, the "
                     "default) or device (s since the first scan, as ?clock=device)");
  command.add_option("--fault", arguments.faults,
                     "Inject a fault, e.g. --fault drop_after_scans=100 (docs/devices.md; "
                     "repeatable)");
}

}  // namespace

void add_scenarios_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("scenarios", "List the built-in simulated scenarios");
  command->callback([] {
    for (const auto& s : scenario_list()) {
      std::printf("%-22s %-7s %s\n", s.name.c_str(), s.platform.c_str(), s.description.c_str());
    }
  });
}

void add_sim_command(CLI::App& app) {
  auto arguments = std::make_shared<SimArguments>();
  CLI::App* command = app.add_subcommand(
      "sim",
      "Simulate a scenario: laser.log, imu.log, gps.log, truth.tum, markers.txt, scenario.yaml");
  command
      ->add_option("--scenario", arguments->scenario, "Scenario name (see 'laserslam scenarios')")
      ->required();
  command->add_option("--out", arguments->out, "Output folder (not with --serve)");
  add_serve_options(*command, *arguments);
  CLI::Option* seed =
      command->add_option("--seed", arguments->seed, "Seed of every noise source (default 1)");
  command->add_option("--laser", arguments->laser,
                      "Replace the scenario's laser by a preset (" + presets_text() +
                          "), keeping its scan rate; applied before --config and --set");
  command
      ->add_option("--config", arguments->config_file,
                   "YAML options (or a scenario.yaml from an earlier run)")
      ->check(CLI::ExistingFile);
  command->add_option("--set", arguments->overrides,
                      "Override one option, e.g. --set gps.horizontal_noise_m=0.05 (repeatable)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  command->add_flag("--print-options", arguments->print_options,
                    "Print the scenario's options as YAML and exit");
  command->callback([arguments, seed] {
    ScenarioOptions options = scenario_defaults(arguments->scenario);
    if (!arguments->laser.empty()) apply_laser_preset(arguments->laser, options);
    if (!arguments->config_file.empty()) load_config(arguments->config_file, options);
    for (const auto& assignment : arguments->overrides) set_option(options, assignment);
    if (seed->count() > 0) options.seed = arguments->seed;
    options.validate();
    if (arguments->print_options) {
      std::fputs(options_to_yaml(options).c_str(), stdout);
      return;
    }
    if (!arguments->serve.device.empty()) {
      serve(*arguments, options);
      return;
    }
    if (arguments->out.empty()) throw ConfigError("--out", "required (or --serve DEVICE)");
    ScenarioRun run = make_scenario(options);
    const OutputDirectory output_directory(arguments->out);
    ProgressReporter progress("simulating " + options.scenario, "scans", !arguments->quiet);
    const ScenarioOutput output = write_scenario(run, arguments->out, progress.callback());
    progress.finish();
    if (!arguments->quiet) {
      std::printf("%s (seed %llu): %lld scans, %.1f m in %.1f s simulated, written to %s\n",
                  options.scenario.c_str(), static_cast<unsigned long long>(options.seed),
                  static_cast<long long>(output.metrics.number("scans")),
                  output.metrics.number("path_length_m"), output.metrics.number("duration_s"),
                  arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

// laserslam navigate --scenario wheelchair-outdoor [--goal X,Y] [--seed N] --out DIR: the
// wheelchair's closed loop (localization → steering → navigation) on the simulator, or with
// --sensor URI --platform tcp://HOST:PORT on a scanner and a platform channel (a device).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/wheelchair/device_platform.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"
#include "laserslam/sim/worlds.h"
#include "live_slam.h"
#include "serve.h"

namespace laserslam::cli {
namespace {

struct NavigateArguments {
  std::string scenario;
  std::string out;
  std::vector<double> goal;
  std::vector<double> start;
  std::uint64_t seed = 1;
  bool quiet = false;
  ConfigArguments config;
  ServeArguments serve;
  LiveArguments live;    // --sensor: the scans from a scanner ...
  std::string platform;  // ... and the platform channel (both or neither)
};

std::string format_point(const Eigen::Vector2d& p) {
  std::ostringstream text;
  text.precision(4);
  text << "(" << p.x() << ", " << p.y() << ")";
  return text.str();
}

void check_finite(const std::vector<double>& values, const char* option, const char* what) {
  for (const double v : values) {
    if (!std::isfinite(v)) throw ConfigError(option, what);
  }
}

// The task: drawn from the seed, or --goal with --start (or the scenario's route start).
NavigationTask task_from(const NavigateArguments& arguments, const NavigationSite& site,
                         const NavigationRunOptions& options) {
  if (arguments.goal.empty() && arguments.start.empty()) {
    const auto drawn = random_task(site, options, arguments.seed);
    if (!drawn) throw CommandFailed(kTaskFailed, "no reachable start and goal found for this seed");
    return *drawn;
  }
  if (arguments.goal.empty()) throw ConfigError("--start", "needs --goal as well");
  NavigationTask task;
  task.goal = {arguments.goal[0], arguments.goal[1]};
  task.start = arguments.start.empty() ? Pose2(urban_loop().front(), 0.0)
                                       : Pose2(arguments.start[0], arguments.start[1],
                                               arguments.start[2] * std::numbers::pi / 180.0);
  return task;
}

// Bad goals are the task's failure, said before anything runs.
void check_reachable(const NavigationSite& site, const NavigationTask& task) {
  const ShortestPath check = shortest_path(site, task.start.translation(), task.goal);
  if (check.status == PlanStatus::kFound) return;
  const std::string where =
      check.status == PlanStatus::kStartOutside || check.status == PlanStatus::kStartBlocked
          ? " start " + format_point(task.start.translation())
          : " goal " + format_point(task.goal);
  throw CommandFailed(kTaskFailed, std::string(describe(check.status)) + ":" + where);
}

// The closed loop against devices: the platform channel first (its greeting says the clock the
// scanner must stamp on), then the scanner, recorded to OUT/input.clf with the odometry.
// `live`: the live page's feed (--serve), or nullptr.
NavigationRunResult navigate_devices(const NavigateArguments& arguments,
                                     const ScenarioOptions& scenario, const NavigationSite& site,
                                     const NavigationTask& task,
                                     const NavigationRunOptions& options,
                                     const ProgressCallback& progress, LiveFeed* live) {
  PlatformLink link(arguments.platform, 5.0);
  DeviceOptions defaults;
  defaults.clock = link.hello().clock;
  LiveDevice device(arguments.live, arguments.quiet, defaults);
  if (device.options().clock != link.hello().clock) {
    throw ConfigError("--sensor",
                      "the platform stamps its odometry on the " +
                          std::string(link.hello().clock == ScanClock::kHost ? "host" : "device") +
                          " clock: the scanner must too (leave out clock=)");
  }
  // Lock-step: every scan is a control cycle and waits. Real time: the scans a slow cycle could
  // not take wait too and are caught up; DevicePlatform drops those older than its
  // max_scan_age_s, so the queue's bound only caps memory.
  LiveScanFeed feed(device.source(), std::filesystem::path(arguments.out) / "input.clf",
                    kNavigationQueueScans, arguments.live.live.flush_interval_s,
                    arguments.live.live.max_scans);
  DevicePlatform platform(feed, link, {scenario.laser_mount.planar(), 1.0}, &device.stop(),
                          [&](const DeviceEvent& e) { device.console().event(e); });
  NavigationRunResult result = run_navigation(platform, site, task, options, progress, live);
  feed.stop();
  feed.finish();
  device.source().close();
  device.console().finish();
  set_live_metrics(result.metrics, platform.statistics());
  return result;
}

void run_navigate(const NavigateArguments& arguments) {
  ScenarioOptions scenario = scenario_defaults(arguments.scenario);
  if (scenario.platform != Platform::kRobot) {
    throw ConfigError("--scenario", "'" + arguments.scenario +
                                        "' is not a robot scenario (try wheelchair-outdoor)");
  }
  if (arguments.live.enabled() != !arguments.platform.empty()) {
    throw ConfigError(arguments.live.enabled() ? "--platform" : "--sensor",
                      "a device run needs both --sensor and --platform");
  }
  if (arguments.live.enabled() && arguments.goal.empty()) {
    throw ConfigError("--goal", "required with --sensor (the chair is where it is)");
  }
  scenario.seed = arguments.seed;
  NavigationRunOptions options = arguments.config.load(NavigationRunOptions{});
  options.fastslam.seed = arguments.seed;
  check_finite(arguments.goal, "--goal", "coordinates must be finite numbers");
  check_finite(arguments.start, "--start", "values must be finite numbers");
  const NavigationSite site = make_navigation_site(scenario, options);
  const NavigationTask task = task_from(arguments, site, options);
  check_reachable(site, task);
  const OutputDirectory output_directory(arguments.out);
  LiveSession live(arguments.serve, "laserslam navigate: " + arguments.scenario);
  ProgressReporter progress("navigating", "cycles", !arguments.quiet);
  const NavigationRunResult result = [&] {
    if (!arguments.live.enabled()) {
      return run_navigation(scenario, site, task, options, progress.callback(), live.feed());
    }
    try {
      return navigate_devices(arguments, scenario, site, task, options, progress.callback(),
                              live.feed());
    } catch (const DeviceError& error) {  // the platform refused, gone, or no first scan
      throw CommandFailed(kTaskFailed, error.what());
    } catch (const ProtocolError& error) {  // not a platform channel
      throw CommandFailed(kTaskFailed, error.what());
    }
  }();
  progress.finish();
  write_navigation_outputs(arguments.out, result, site);
  live.finish(final_frame(result.estimate, result.laser_map, MapExportOptions{}));
  if (!arguments.quiet) {
    std::printf("%s -> %s: %s; written to %s\n", format_point(task.start.translation()).c_str(),
                format_point(task.goal).c_str(), result.summary().c_str(), arguments.out.c_str());
  }
  // Interrupted (SIGINT/SIGTERM): the outputs of the run so far are written; that is all.
  if (result.stopped_by == "interrupted") return;
  if (!result.reached) throw CommandFailed(kTaskFailed, "goal not reached: " + result.summary());
}

}  // namespace

void add_navigate_command(CLI::App& app) {
  auto arguments = std::make_shared<NavigateArguments>();
  CLI::App* command = app.add_subcommand(
      "navigate",
      "Drive the simulated wheelchair to a goal: FastSLAM localization, VFH+ steering, A* "
      "navigation; navigation.png, laser.log, trajectories, metrics.json");
  command->add_option("--scenario", arguments->scenario, "A robot scenario (wheelchair-outdoor)")
      ->required();
  command->add_option("--out", arguments->out, "Output folder")->required();
  command
      ->add_option("--goal", arguments->goal, "Goal X,Y in metres (default: drawn from the seed)")
      ->delimiter(',')
      ->expected(2);
  command
      ->add_option("--start", arguments->start,
                   "Start X,Y,HEADING_DEG (default: drawn from the seed; with --goal and no "
                   "--start, the scenario's route start)")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--seed", arguments->seed, "Seed of the task and every noise source");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->serve.add_to(*command);
  arguments->live.add_to(*command, false);
  command->add_option("--platform", arguments->platform,
                      "With --sensor: the platform channel, tcp://HOST:PORT (the motor controller "
                      "that takes the velocity commands and reports odometry; docs/devices.md)");
  arguments->config.add_to(*command);
  command->callback([arguments] { run_navigate(*arguments); });
}

}  // namespace laserslam::cli

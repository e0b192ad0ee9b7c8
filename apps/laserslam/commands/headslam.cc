// laserslam headslam --log LASER.log --imu IMU.log --out DIR: helmet SLAM for a walking person.
// laserslam headslam --sensor URI --imu IMU.log --out DIR: the same while the scanner runs and
// an IMU logger writes IMU.log.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/marker_file.h"
#include "laserslam/pipelines/helmet/headslam_outputs.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/helmet/live_headslam.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "live_slam.h"
#include "serve.h"

namespace laserslam::cli {
namespace {

struct HeadSlamArguments {
  std::string log;
  std::string imu;
  std::string out;
  std::string markers;
  std::string preset = "laserslam";
  std::size_t particles = 0;
  std::size_t threads = 0;
  bool quiet = false;
  ConfigArguments config;
  LogTopicArguments topics;
  ServeArguments serve;
  LiveArguments live;  // --sensor: a live scanner instead of --log
  double imu_wait_s = 1.0;
};

// Markers and outputs: the same for a log and a live run. Returns the marker errors (if
// --markers) for the summary line.
std::optional<MarkerErrorReport> write_headslam_results(HeadSlamResult& result,
                                                        const HeadSlamOptions& options,
                                                        const HeadSlamArguments& arguments) {
  std::optional<MarkerErrorReport> report;
  if (!arguments.markers.empty()) {
    report = evaluate_headslam_markers(result, read_markers(arguments.markers), arguments.markers);
  }
  result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
  write_headslam_outputs(arguments.out, result, options, report);
  return report;
}

void print_headslam_summary(const HeadSlamResult& result,
                            const std::optional<MarkerErrorReport>& report,
                            const HeadSlamArguments& arguments) {
  if (arguments.quiet) return;
  std::printf("%zu scans, %zu updates, %zu steps, %.1f s", result.statistics.scans,
              result.statistics.updates, result.steps.size(), result.metrics.number("wall_time_s"));
  if (report) {
    std::printf("; marker error max %.2f m, mean %.2f m, final %.2f m", report->max_error_m,
                report->mean_error_m, report->final_error_m);
  }
  std::printf("; outputs in %s\n", arguments.out.c_str());
}

// OUT/run.mcap: the logs read again (the IMU log once, also when it is the laser log) with the
// trajectory and map. The map is built from the scans projected by the IMU's attitude: no
// snapshots to replay.
void write_headslam_run_mcap(const HeadSlamResult& result, const HeadSlamOptions& options,
                             const HeadSlamArguments& arguments) {
  const auto laser = open_log(arguments.log, arguments.topics.options());
  std::vector<MeasurementSource*> logs = {laser.get()};
  std::unique_ptr<MeasurementSource> imu;
  if (!arguments.imu.empty() && !std::filesystem::equivalent(arguments.imu, arguments.log)) {
    imu = open_log(arguments.imu, arguments.topics.options());
    logs.push_back(imu.get());
  }
  write_run_mcap(
      std::filesystem::path(arguments.out) / "run.mcap", logs,
      {result.trajectory, TrajectoryFrame::kBase, result.grid, options.map_export, std::nullopt},
      options.run_mcap);
}

// `headslam --log LASER [--imu IMU]`: the filter over the logs (the live page fed, with
// --serve), then every output and run.mcap.
void run_log_headslam(const HeadSlamArguments& arguments, const HeadSlamOptions& options) {
  auto laser = open_log(arguments.log, arguments.topics.options());
  auto imu = arguments.imu.empty() ? nullptr : open_log(arguments.imu, arguments.topics.options());
  if (!arguments.markers.empty()) read_markers(arguments.markers);  // fails early
  const OutputDirectory output_directory(arguments.out);
  LiveSession live(arguments.serve, "laserslam headslam: " + arguments.log);
  ProgressReporter progress("headslam", "scans", !arguments.quiet);
  std::vector<MeasurementSource*> sources = {laser.get()};
  if (imu) sources.push_back(imu.get());  // else the IMU lines are the laser log's
  HeadSlamResult result = run_headslam(sources, options, progress.callback(), live.feed());
  progress.finish();
  const std::optional<MarkerErrorReport> report =
      write_headslam_results(result, options, arguments);
  write_headslam_run_mcap(result, options, arguments);
  live.finish(final_frame(result.trajectory, result.grid, options.map_export));
  print_headslam_summary(result, report, arguments);
}

// The live front end on the scanner and the growing IMU log, then the back end on what they
// recorded (OUT/input.clf, OUT/imu.log), as `headslam --log OUT/input.clf --imu OUT/imu.log`.
void run_live_headslam(const HeadSlamArguments& arguments, const HeadSlamOptions& options) {
  const OutputDirectory output_directory(arguments.out);
  const std::filesystem::path out(arguments.out);
  LiveDevice device(arguments.live, arguments.quiet);
  GrowingLog imu(arguments.imu);
  LiveHeadSlamOptions live{arguments.live.live, arguments.imu_wait_s};
  const LiveHeadSlamStatistics statistics = run_live_headslam(
      device.source(), imu, options, live, out, out / "input.clf", out / "imu.log",
      [&](const DeviceEvent& e) { device.console().event(e); },
      [&](const LiveSlamProgress& p) { device.status("headslam", p); });
  device.source().close();
  device.console().finish();
  if (statistics.scans.processed == 0) {
    throw CommandFailed(kTaskFailed, device.source().failure().value_or(
                                         statistics.scans.received == 0
                                             ? "no scan arrived"
                                             : "no scan had an IMU sample from " + arguments.imu) +
                                         " (nothing to map)");
  }
  auto laser = open_log((out / "input.clf").string());
  auto imu_copy = open_log((out / "imu.log").string());
  HeadSlamOptions back_end = options;
  back_end.skip_scans_without_imu = true;  // the IMU logger may have stopped before the laser
  ProgressReporter progress("headslam (back end)", "scans", !arguments.quiet);
  HeadSlamResult result =
      run_headslam({laser.get(), imu_copy.get()}, back_end, progress.callback());
  progress.finish();
  set_live_metrics(result.metrics, statistics.scans);
  result.metrics.set("live_imu_samples", statistics.imu_samples);
  result.metrics.set("live_scans_without_imu", statistics.scans_without_imu);
  const std::optional<MarkerErrorReport> report =
      write_headslam_results(result, options, arguments);
  print_headslam_summary(result, report, arguments);
  if (device.source().failure()) throw CommandFailed(kTaskFailed, *device.source().failure());
}

}  // namespace

void add_headslam_command(CLI::App& app) {
  auto arguments = std::make_shared<HeadSlamArguments>();
  CLI::App* command = app.add_subcommand(
      "headslam",
      "Helmet SLAM for a walking person (laser + IMU on the head): map.pgm/yaml/png, "
      "trajectory.tum, markers.csv, marker_errors.png, metrics.json");
  command->add_option("--log", arguments->log, log_help("Laser log"));
  arguments->topics.add_to(*command);
  arguments->live.add_to(*command);
  command->add_option("--imu", arguments->imu,
                      "IMU log (CARMEN IMU lines with orientation, plain or .gz; default: the "
                      "IMU lines of --log, as `record --imu` writes them); with --sensor a plain "
                      "log being written (read as it grows), required");
  command->add_option("--imu-wait", arguments->imu_wait_s,
                      "With --sensor: seconds a scan waits for the IMU log to pass its time "
                      "(default 1; then it is dropped)");
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--markers", arguments->markers,
                      "Surveyed markers: 'id x_m y_m timestamp_s' per pass (or 'id timestamp_s' "
                      "for a later pass); errors at them go to markers.csv and metrics.json");
  command->add_option("--preset", arguments->preset,
                      "Built-in settings under --config/--set: 'laserslam' (the default, ours, "
                      "= configs/headslam.yaml) or 'paper' (the helmet paper's GMapping "
                      "settings, = configs/headslam-paper.yaml)");
  CLI::Option* particles = command->add_option(
      "--particles", arguments->particles, "Number of particles (same as --set slam.particles=N)");
  CLI::Option* threads = command->add_option(
      "--threads", arguments->threads, "Worker threads, 0 = all cores (never changes the result)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  arguments->serve.add_to(*command);
  command->callback([arguments, particles, threads] {
    HeadSlamOptions options = arguments->config.load(headslam_preset(arguments->preset));
    if (particles->count() > 0) options.slam.particles = arguments->particles;
    if (threads->count() > 0) options.slam.threads = arguments->threads;
    options.validate();
    if (arguments->live.enabled()) {
      if (arguments->imu.empty()) throw ConfigError("--imu", "required with --sensor");
      // The live front end does not feed the page yet: refused rather than silently unserved.
      if (arguments->serve.port >= 0) throw ConfigError("--serve", "not with --sensor (yet)");
      if (!arguments->markers.empty()) read_markers(arguments->markers);  // fails early
      run_live_headslam(*arguments, options);
      return;
    }
    if (arguments->log.empty()) throw ConfigError("--log", "required (or --sensor URI)");
    run_log_headslam(*arguments, options);
  });
}

}  // namespace laserslam::cli

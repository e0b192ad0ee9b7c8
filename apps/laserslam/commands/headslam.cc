// laserslam headslam --log LASER.log --imu IMU.log --out DIR: helmet SLAM for a walking person.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/marker_file.h"
#include "laserslam/pipelines/headslam_outputs.h"
#include "laserslam/pipelines/headslam_presets.h"
#include "laserslam/pipelines/live_frames.h"
#include "laserslam/pipelines/run_recording.h"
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
};

}  // namespace

void add_headslam_command(CLI::App& app) {
  auto arguments = std::make_shared<HeadSlamArguments>();
  CLI::App* command = app.add_subcommand(
      "headslam",
      "Helmet SLAM for a walking person (laser + IMU on the head): map.pgm/yaml/png, "
      "trajectory.tum, markers.csv, marker_errors.png, metrics.json");
  command->add_option("--log", arguments->log, log_help("Laser log"))->required();
  arguments->topics.add_to(*command);
  command
      ->add_option("--imu", arguments->imu,
                   "IMU log (CARMEN IMU lines with orientation, plain or .gz)")
      ->required();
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
    auto laser = open_log(arguments->log, arguments->topics.options());
    auto imu = open_log(arguments->imu, arguments->topics.options());
    std::vector<ReferenceMarker> markers;
    if (!arguments->markers.empty()) markers = read_markers(arguments->markers);
    const OutputDirectory output_directory(arguments->out);
    LiveSession live(arguments->serve, "laserslam headslam: " + arguments->log);
    ProgressReporter progress("headslam", "scans", !arguments->quiet);
    HeadSlamResult result =
        run_headslam({laser.get(), imu.get()}, options, progress.callback(), live.feed());
    progress.finish();
    std::optional<MarkerErrorReport> report;
    if (!arguments->markers.empty()) {
      report = evaluate_headslam_markers(result, markers, arguments->markers);
    }
    result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
    write_headslam_outputs(arguments->out, result, options, report);
    // The map is built from the scans projected by the IMU's attitude: no snapshots to replay.
    const auto laser_again = open_log(arguments->log, arguments->topics.options());
    std::vector<MeasurementSource*> logs = {laser_again.get()};
    std::unique_ptr<MeasurementSource> imu_again;
    if (!std::filesystem::equivalent(arguments->imu, arguments->log)) {
      imu_again = open_log(arguments->imu, arguments->topics.options());
      logs.push_back(imu_again.get());
    }
    write_run_mcap(
        std::filesystem::path(arguments->out) / "run.mcap", logs,
        {result.trajectory, TrajectoryFrame::kBase, result.grid, options.map_export, std::nullopt},
        options.run_mcap);
    live.finish(final_frame(result.trajectory, result.grid, options.map_export));
    if (!arguments->quiet) {
      std::printf("%zu scans, %zu updates, %zu steps, %.1f s", result.statistics.scans,
                  result.statistics.updates, result.steps.size(),
                  result.metrics.number("wall_time_s"));
      if (report) {
        std::printf("; marker error max %.2f m, mean %.2f m, final %.2f m", report->max_error_m,
                    report->mean_error_m, report->final_error_m);
      }
      std::printf("; outputs in %s\n", arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

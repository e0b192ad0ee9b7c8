// laserslam localize --map map.yaml --log FILE --out DIR: Monte Carlo localization in a fixed map.
#include <cstdio>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/pipelines/slam/localize_job.h"

namespace laserslam::cli {
namespace {

struct LocalizeArguments {
  std::string map;
  std::string log;
  std::string out;
  std::vector<double> initial_pose;
  std::size_t particles = 0;
  std::size_t threads = 0;
  bool no_odometry = false;
  bool quiet = false;
  ConfigArguments config;
  LogTopicArguments topics;
};

}  // namespace

void add_localize_command(CLI::App& app) {
  auto arguments = std::make_shared<LocalizeArguments>();
  CLI::App* command =
      app.add_subcommand("localize",
                         "Localize a log in a fixed map (map.yaml + image): trajectory.tum, "
                         "localization.png, metrics.json");
  command->add_option("--map", arguments->map, "Map (map_server YAML)")->required();
  command->add_option("--log", arguments->log, log_help("Laser log"))->required();
  arguments->topics.add_to(*command);
  command->add_option("--out", arguments->out, "Output folder")->required();
  command
      ->add_option("--initial-pose", arguments->initial_pose,
                   "Start pose x y theta in the map frame (default: the first odometry pose)")
      ->expected(3);
  CLI::Option* particles =
      command->add_option("--particles", arguments->particles, "Number of particles");
  CLI::Option* threads =
      command->add_option("--threads", arguments->threads, "Worker threads, 0 = all cores");
  command->add_flag("--no-odometry", arguments->no_odometry,
                    "Ignore odometry (constant-velocity guess plus scan matching)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, particles, threads] {
    LocalizeJobOptions options = arguments->config.load(LocalizeJobOptions{});
    if (particles->count() > 0) options.localization.particles = arguments->particles;
    if (threads->count() > 0) options.localization.threads = arguments->threads;
    if (arguments->no_odometry) options.localization.motion_source = MotionSource::kNone;
    options.validate();
    const OccupancyGrid map = read_map(arguments->map);
    std::optional<Pose2> initial;
    if (!arguments->initial_pose.empty()) {
      initial =
          Pose2(arguments->initial_pose[0], arguments->initial_pose[1], arguments->initial_pose[2]);
    }
    auto source = open_log(arguments->log, arguments->topics.options());
    const OutputDirectory output_directory(arguments->out);
    ProgressReporter progress("localize", "scans", !arguments->quiet);
    LocalizeJobResult result =
        run_localize_job(*source, map, options, initial, progress.callback());
    progress.finish();
    report_log_warnings(*source);
    result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
    write_localize_job_outputs(arguments->out, result, map, options);
    write_run_mcap(
        std::filesystem::path(arguments->out) / "run.mcap",
        {open_log(arguments->log, arguments->topics.options()).get()},
        {result.trajectory, TrajectoryFrame::kBase, map, options.map_export, std::nullopt},
        options.run_mcap);
    if (!arguments->quiet) {
      std::printf("%zu scans localized (%.0f%% tracked), %.1f s; outputs in %s\n",
                  result.statistics.scans, 100.0 * result.metrics.number("tracked_fraction"),
                  result.metrics.number("wall_time_s"), arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

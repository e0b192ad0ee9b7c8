// laserslam slam --log FILE --out DIR: particle-filter SLAM (map, trajectory, statistics).
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/slam_job.h"

namespace laserslam::cli {
namespace {

struct SlamArguments {
  std::string log;
  std::string out;
  std::string resume;
  std::size_t particles = 0;  // 0: from the options
  std::size_t threads = 0;
  bool no_odometry = false;
  bool skip_bad_lines = false;
  double range_max_m = 0.0;
  bool quiet = false;
  ConfigArguments config;
};

}  // namespace

void add_slam_command(CLI::App& app) {
  auto arguments = std::make_shared<SlamArguments>();
  CLI::App* command = app.add_subcommand(
      "slam",
      "Particle-filter SLAM from a log: map.pgm/yaml/png, trajectory.tum, corrected.log, "
      "state.lss, neff.csv, metrics.json");
  command->add_option("--log", arguments->log, "Laser log (CARMEN, plain or .gz)")->required();
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--resume", arguments->resume,
                      "Continue the map of an earlier run (its output folder, holding state.lss)");
  CLI::Option* particles = command->add_option(
      "--particles", arguments->particles, "Number of particles (same as --set slam.particles=N)");
  CLI::Option* threads = command->add_option(
      "--threads", arguments->threads, "Worker threads, 0 = all cores (never changes the result)");
  command->add_flag("--no-odometry", arguments->no_odometry,
                    "Ignore odometry: constant-velocity guess plus scan matching "
                    "(same as --set slam.motion_source=none)");
  command->add_option("--range-max", arguments->range_max_m,
                      "Treat readings at or beyond this range as no-returns");
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, particles, threads] {
    SlamJobOptions options = arguments->config.load(SlamJobOptions{});
    if (particles->count() > 0) options.slam.particles = arguments->particles;
    if (threads->count() > 0) options.slam.threads = arguments->threads;
    if (arguments->no_odometry) options.slam.motion_source = MotionSource::kNone;
    options.validate();
    std::optional<SlamState> resume;
    if (!arguments->resume.empty()) {
      resume = read_slam_state(std::filesystem::path(arguments->resume) / "state.lss");
    }
    LogSourceOptions log_options;
    log_options.carmen.skip_bad_lines = arguments->skip_bad_lines;
    log_options.carmen.range_max_override_m = arguments->range_max_m;
    auto source = open_log(arguments->log, log_options);
    prepare_output_directory(arguments->out);
    ProgressReporter progress("slam", "scans", !arguments->quiet);
    SlamJobResult result = run_slam_job(*source, options, resume, progress.callback());
    progress.finish();
    result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
    if (const auto* carmen = dynamic_cast<const CarmenReader*>(source.get())) {
      const auto& stats = carmen->statistics();
      result.metrics.set("bad_lines", stats.bad_lines);
      if (stats.bad_lines > 0) {
        std::fprintf(stderr, "laserslam: warning: skipped %zu bad lines, first: %s\n",
                     stats.bad_lines, stats.first_bad_line_errors.front().c_str());
      }
    }
    auto again = open_log(arguments->log, log_options);
    write_slam_job_outputs(arguments->out, result, options, again.get());
    if (!arguments->quiet) {
      std::printf("%zu scans, %zu updates, %zu resamplings, %.1f s; outputs in %s\n",
                  result.statistics.scans, result.statistics.updates, result.statistics.resamplings,
                  result.metrics.number("wall_time_s"), arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

// laserslam map --log FILE --out DIR: occupancy grid from the poses logged with each scan.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/pipelines/slam/map_job.h"

namespace laserslam::cli {
namespace {

struct MapArguments {
  std::string log;
  std::string out;
  double resolution_m = 0.0;  // 0: from the options
  double range_max_m = 0.0;
  bool skip_bad_lines = false;
  bool quiet = false;
  LogTopicArguments topics;
  ConfigArguments config;
};

}  // namespace

void add_map_command(CLI::App& app) {
  auto arguments = std::make_shared<MapArguments>();
  CLI::App* command = app.add_subcommand(
      "map", "Map a log at its logged (e.g. corrected) poses: map.pgm/yaml/png, trajectory.tum");
  command->add_option("--log", arguments->log, log_help("Laser log"))->required();
  command->add_option("--out", arguments->out, "Output folder")->required();
  CLI::Option* resolution = command->add_option(
      "--resolution", arguments->resolution_m,
      "Cell size in metres (same as --set mapper.grid.resolution_m=..., default 0.05)");
  command->add_option("--range-max", arguments->range_max_m,
                      "Treat readings at or beyond this range as no-returns");
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->topics.add_to(*command);
  arguments->config.add_to(*command);
  command->callback([arguments, resolution] {
    MapJobOptions options = arguments->config.load(MapJobOptions{});
    if (resolution->count() > 0) {
      if (!(arguments->resolution_m > 0.0)) {
        throw ConfigError("--resolution", "must be > 0, got " + resolution->as<std::string>());
      }
      options.mapper.grid.resolution_m = arguments->resolution_m;
    }
    LogSourceOptions log_options;
    log_options.carmen.skip_bad_lines = arguments->skip_bad_lines;
    log_options.carmen.range_max_override_m = arguments->range_max_m;
    arguments->topics.apply(log_options);
    auto source = open_log(arguments->log, log_options);
    const OutputDirectory output_directory(arguments->out);
    ProgressReporter progress("mapping", "scans", !arguments->quiet);
    MapJobResult result = run_map_job(*source, options, progress.callback());
    progress.finish();
    report_log_warnings(*source);
    if (const auto* carmen = dynamic_cast<const CarmenReader*>(source.get())) {
      const auto& stats = carmen->statistics();
      result.metrics.set("bad_lines", stats.bad_lines);
      result.metrics.set("unknown_lines", stats.unknown_lines());
      if (stats.bad_lines > 0) {
        std::fprintf(stderr, "laserslam: warning: skipped %zu bad lines, first: %s\n",
                     stats.bad_lines, stats.first_bad_line_errors.front().c_str());
      }
    }
    write_map_job_outputs(arguments->out, result, options);
    const auto log_again = open_log(arguments->log, log_options);
    write_run_mcap(std::filesystem::path(arguments->out) / "run.mcap", {log_again.get()},
                   {result.mapper.trajectory(), TrajectoryFrame::kLaser, result.mapper.grid(),
                    options.map_export, options.mapper},
                   options.run_mcap);
    if (!arguments->quiet) {
      std::printf("%zu scans, %zu cells updated, map written to %s\n",
                  result.mapper.scans_inserted(), result.mapper.cells_updated(),
                  arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

// laserslam landmarks --log FILE [--out DIR]: CSS corners and poles of every scan of a log.
#include <cstdio>
#include <optional>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/wheelchair/landmarks_job.h"

namespace laserslam::cli {
namespace {

struct LandmarksArguments {
  std::string log;
  std::string out;
  bool skip_bad_lines = false;
  bool quiet = false;
  ConfigArguments config;
  LogTopicArguments topics;
};

}  // namespace

void add_landmarks_command(CLI::App& app) {
  auto arguments = std::make_shared<LandmarksArguments>();
  CLI::App* command = app.add_subcommand(
      "landmarks",
      "Extract curvature-scale-space corners and poles from every scan: a summary, and with "
      "--out landmarks.csv and metrics.json");
  command->add_option("--log", arguments->log, log_help("Laser log"))->required();
  arguments->topics.add_to(*command);
  command->add_option("--out", arguments->out, "Output folder (landmarks.csv, metrics.json)");
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments] {
    const auto options = arguments->config.load(LandmarkExtractorOptions{});
    LogSourceOptions log_options = arguments->topics.options();
    log_options.carmen.skip_bad_lines = arguments->skip_bad_lines;
    auto source = open_log(arguments->log, log_options);
    std::optional<OutputDirectory> output_directory;
    if (!arguments->out.empty()) output_directory.emplace(arguments->out);
    ProgressReporter progress("landmarks", "scans", !arguments->quiet);
    const LandmarksJobResult result = run_landmarks_job(*source, options, progress.callback());
    progress.finish();
    report_log_warnings(*source);
    if (!arguments->out.empty()) write_landmarks_outputs(arguments->out, result);
    const Metrics& m = result.metrics;
    std::printf(
        "%lld scans, %lld corners (%.2f per scan), %lld poles (%.2f per scan), %.3f ms per "
        "scan%s%s\n",
        static_cast<long long>(m.number("scans")), static_cast<long long>(m.number("corners")),
        m.number("corners_per_scan"), static_cast<long long>(m.number("poles")),
        m.number("poles_per_scan"), m.number("time_per_scan_ms"),
        arguments->out.empty() ? "" : ", written to ", arguments->out.c_str());
  });
}

}  // namespace laserslam::cli

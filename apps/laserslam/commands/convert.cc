// laserslam convert --log IN --out OUT.mcap: a log as a ROS 2 bag (MCAP, or a rosbag2 folder).
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/pipelines/logs/log_conversion.h"

namespace laserslam::cli {
namespace {

struct ConvertArguments {
  std::string log;
  std::string out;
  bool skip_bad_lines = false;
  bool quiet = false;
  LogTopicArguments topics;
};

}  // namespace

void add_convert_command(CLI::App& app) {
  auto arguments = std::make_shared<ConvertArguments>();
  CLI::App* command = app.add_subcommand(
      "convert",
      "Write a log as a ROS 2 bag: MCAP with the standard message definitions (opens in "
      "Foxglove, plays with ros2 bag play)");
  command->add_option("--log", arguments->log, log_help("Log to convert"))->required();
  command
      ->add_option("--out", arguments->out,
                   "OUT.mcap: one MCAP file; any other name: a rosbag2 bag folder "
                   "(metadata.yaml and OUT_0.mcap)")
      ->required();
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->topics.add_to(*command);
  command->callback([arguments] {
    LogSourceOptions options = arguments->topics.options();
    options.carmen.skip_bad_lines = arguments->skip_bad_lines;
    auto source = open_log(arguments->log, options);
    ProgressReporter progress("converting", "messages", !arguments->quiet);
    const std::filesystem::path out(arguments->out);
    const LogConversionResult result =
        out.extension() == ".mcap" ? convert_log_to_mcap(*source, out, progress.callback())
                                   : convert_log_to_rosbag2(*source, out, progress.callback());
    progress.finish();
    report_log_warnings(*source);
    if (!arguments->quiet) {
      for (const auto& [topic, count] : result.messages)
        std::printf("%-16s %zu messages\n", topic.c_str(), count);
      if (result.skipped > 0)
        std::printf("not written (no ROS 2 message for them): %zu\n", result.skipped);
      std::printf("written to %s\n", arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli

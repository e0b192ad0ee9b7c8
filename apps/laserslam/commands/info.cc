// laserslam info --log FILE: what a log holds.
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/logs/log_summary.h"

namespace laserslam::cli {
namespace {

struct InfoArguments {
  std::string log;
  bool skip_bad_lines = false;
  bool json = false;
  LogTopicArguments topics;
};

// ns since the epoch as seconds with all nine decimals (rosbag2 prints them so).
std::string seconds_ns(std::uint64_t ns) {
  char text[48];
  std::snprintf(text, sizeof(text), "%llu.%09llu",
                static_cast<unsigned long long>(ns / 1000000000ULL),
                static_cast<unsigned long long>(ns % 1000000000ULL));
  return text;
}

void print_bag(const BagSource& bag) {
  std::size_t messages = 0;
  for (const auto& topic : bag.topics()) messages += topic.messages;
  std::printf("bag messages: %zu\n", messages);
  if (const auto range = bag.time_range_ns()) {
    std::printf("bag start: %s s\nbag end: %s s\nbag duration: %s s\n",
                seconds_ns(range->first).c_str(), seconds_ns(range->second).c_str(),
                seconds_ns(range->second - range->first).c_str());
  }
  std::printf("bag topics:\n");
  for (const auto& topic : bag.topics()) {
    std::printf("  %-24s %-28s %8zu messages%s%s\n", topic.topic.c_str(), topic.type.c_str(),
                topic.messages, topic.role.empty() ? "" : "  (read as ",
                topic.role.empty() ? "" : (topic.role + ")").c_str());
  }
  const auto& stats = bag.statistics();
  std::printf("odometry from: %s\n", stats.odometry_source.c_str());
  if (stats.scans_without_odometry > 0) {
    std::printf("warning: %zu scans have no odometry within the gap\n",
                stats.scans_without_odometry);
  }
  if (stats.scans_without_laser_offset > 0) {
    std::printf(
        "warning: %zu scans' frame is not connected to the base in tf (offset taken as 0)\n",
        stats.scans_without_laser_offset);
  }
}

void print_summary(const LogSummary& summary, const CarmenReader* carmen) {
  std::printf("duration: %.3f s (%.6f .. %.6f)\n", summary.duration_s(), summary.first_timestamp_s,
              summary.last_timestamp_s);
  std::printf("messages:\n");
  for (const auto& [kind, count] : summary.messages)
    std::printf("  %-10s %zu\n", kind.c_str(), count);
  if (carmen != nullptr) {
    const auto& stats = carmen->statistics();
    std::printf("lines: %zu (comments %zu, unknown %zu, bad %zu)\n", stats.lines,
                stats.comment_lines, stats.unknown_lines(), stats.bad_lines);
    for (const auto& [type, count] : stats.messages)
      std::printf("  %-12s %zu\n", type.c_str(), count);
    for (const auto& [type, count] : stats.unknown) {
      std::printf("  %-12s %zu (unknown type, skipped)\n", type.c_str(), count);
    }
    for (const auto& error : stats.first_bad_line_errors)
      std::printf("  bad line: %s\n", error.c_str());
  }
  for (const auto& [sensor, scans] : summary.scans_by_sensor) {
    std::printf(
        "scans %s: %zu, %zu beams, %.2f..%.2f deg step %.3f deg, range max %.2f m, "
        "%.1f%% no-returns\n",
        sensor.c_str(), scans.scans, scans.beams_max, rad_to_deg(scans.angle_min_rad),
        rad_to_deg(scans.angle_max_rad), rad_to_deg(scans.angle_increment_rad), scans.range_max_m,
        scans.total_beams > 0 ? 100.0 * static_cast<double>(scans.no_return_beams) /
                                    static_cast<double>(scans.total_beams)
                              : 0.0);
  }
  std::printf("odometry path length: %.2f m\n", summary.odometry_path_length_m);
  std::printf("logged laser path length: %.2f m\n", summary.laser_path_length_m);
  if (summary.time_steps_backwards > 0) {
    std::printf("warning: time goes backwards %zu times\n", summary.time_steps_backwards);
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto arguments = std::make_shared<InfoArguments>();
  CLI::App* command = app.add_subcommand("info",
                                         "Message counts, duration, scan geometry and "
                                         "odometry path length of a log");
  command->add_option("--log", arguments->log, log_help("Laser log"))->required();
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--json", arguments->json, "Print the figures as flat JSON instead");
  arguments->topics.add_to(*command);
  command->callback([arguments] {
    LogSourceOptions options;
    options.carmen.skip_bad_lines = arguments->skip_bad_lines;
    arguments->topics.apply(options);
    auto source = open_log(arguments->log, options);
    ProgressReporter progress("reading", "messages");
    const LogSummary summary = summarize_log(*source, progress.callback());
    progress.finish();
    report_log_warnings(*source);
    if (arguments->json) {
      std::cout << summary.metrics().to_json();
    } else {
      print_summary(summary, dynamic_cast<const CarmenReader*>(source.get()));
      if (const auto* bag = dynamic_cast<const BagSource*>(source.get())) print_bag(*bag);
    }
  });
}

}  // namespace laserslam::cli

// laserslam record --sensor URI --out FILE.clf [--duration S] [--max-scans N]: a live sensor's
// scans written to a CARMEN log as they arrive.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/devices/device_source.h"
#include "laserslam/io/carmen_log_appender.h"
#include "live.h"

namespace laserslam::cli {
namespace {

struct RecordArguments {
  std::string sensor;
  std::string out;
  double duration_s = 0.0;
  std::size_t max_scans = 0;
  double flush_interval_s = 0.5;
  ConfigArguments config;
  bool quiet = false;
};

void run_record(const RecordArguments& arguments) {
  if (arguments.out.size() >= 5 && arguments.out.substr(arguments.out.size() - 5) == ".mcap") {
    throw ConfigError("--out", "MCAP recording is not available yet: write a .clf (CARMEN) log");
  }
  const DeviceOptions options = arguments.config.load(DeviceOptions{});
  const SensorUri uri = parse_sensor_uri(arguments.sensor);
  const std::atomic<bool>& stop = install_stop_signals();
  LiveConsole console(!arguments.quiet);
  CarmenLogAppender log(arguments.out, arguments.flush_interval_s);
  log.comment("recorded by laserslam record --sensor " + arguments.sensor);
  DeviceSource source(
      open_device(uri, options), options.reconnect,
      [&console](const DeviceEvent& e) { console.event(e); }, &stop);
  const double start = monotonic_seconds();
  if (arguments.duration_s > 0.0) source.set_end_time(start + arguments.duration_s);
  std::size_t scans = 0;
  while (arguments.max_scans == 0 || scans < arguments.max_scans) {
    auto measurement = source.next();
    if (!measurement) break;
    log.append(*measurement);
    ++scans;
    const double elapsed = monotonic_seconds() - start;
    char text[160];
    std::snprintf(text, sizeof(text), "recording %s: %zu scans, %.1f scans/s, %zu reconnections",
                  arguments.sensor.c_str(), scans, elapsed > 0 ? scans / elapsed : 0.0,
                  source.statistics().lost_links);
    console.status(text);
  }
  source.close();
  log.close();
  console.finish();
  if (!arguments.quiet) {
    std::printf("%zu scans from %s written to %s\n", scans, arguments.sensor.c_str(),
                arguments.out.c_str());
  }
  if (source.failure()) {
    throw CommandFailed(kTaskFailed, *source.failure() + " (the " + std::to_string(scans) +
                                         " scans recorded are in " + arguments.out + ")");
  }
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto arguments = std::make_shared<RecordArguments>();
  CLI::App* command = app.add_subcommand(
      "record", "Record a live laser scanner (LMS1xx, LMS200, URG/UST) to a CARMEN log");
  command
      ->add_option("--sensor", arguments->sensor,
                   "Sensor URI: lms1xx://HOST[:PORT], lms200:///dev/TTY[?baud=38400], "
                   "urg:///dev/TTY or urg://HOST[:PORT] (docs/devices.md)")
      ->required();
  command->add_option("--out", arguments->out, "Log file to write (.clf)")->required();
  command->add_option("--duration", arguments->duration_s, "Stop after this many seconds");
  command->add_option("--max-scans", arguments->max_scans, "Stop after this many scans");
  command->add_option("--flush-interval", arguments->flush_interval_s,
                      "Seconds between writes of the buffered records (default 0.5)");
  arguments->config.add_to(*command);
  command->add_flag("--quiet", arguments->quiet, "No progress line or summary");
  command->callback([arguments] { run_record(*arguments); });
}

}  // namespace laserslam::cli

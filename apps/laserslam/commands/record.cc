// laserslam record --sensor URI [--imu IMU.log] --out FILE.clf|FILE.mcap [--duration S]
// [--max-scans N]: a live sensor's scans written to a CARMEN or ROS 2 MCAP log as they arrive,
// with the IMU samples an IMU logger writes beside the scanner merged in time order.
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli.h"
#include "commands.h"
#include "laserslam/devices/device_source.h"
#include "laserslam/io/imu_log_follower.h"
#include "laserslam/io/log_appender.h"
#include "live.h"

namespace laserslam::cli {
namespace {

struct RecordArguments {
  std::string sensor;
  std::string out;
  double duration_s = 0.0;
  std::size_t max_scans = 0;
  double flush_interval_s = 0.5;
  std::string imu;  // an IMU logger's CARMEN log, being written
  double imu_wait_s = 1.0;
  ConfigArguments config;
  bool quiet = false;
};

// The IMU logger's samples up to the end of the recording: read on until the log passes the last
// scan (or imu_wait_s went by, said on stderr), then everything it holds.
std::size_t finish_imu(ImuLogFollower& imu, double last_scan_s, const RecordArguments& arguments,
                       LogAppender& log, LiveConsole& console) {
  ImuLogFollower::Rest rest = imu.take_rest(last_scan_s, arguments.imu_wait_s);
  for (const ImuSample& sample : rest.samples) log.append(sample);
  if (!rest.covered) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "%s: the IMU log ends at t = %.3f s, before the last scan "
                  "at t = %.3f s (waited %.1f s)",
                  arguments.imu.c_str(), imu.end_s(), last_scan_s, arguments.imu_wait_s);
    console.event({DeviceEvent::Kind::kWarning, text});
  }
  return imu.samples_read();
}

void check_record_arguments(const RecordArguments& arguments) {
  if (!arguments.imu.empty() && arguments.imu == arguments.out) {
    throw ConfigError("--imu", "is the file --out writes");
  }
  if (!(arguments.imu_wait_s > 0.0)) throw ConfigError("--imu-wait", "must be positive");
  if (!is_recording_path(arguments.out)) {
    throw ConfigError(
        "--out",
        "'" + arguments.out + "': a recording is a .clf or .log (CARMEN) or a .mcap (ROS 2) file");
  }
}

// No scan came (the device refused, never answered, the duration or SIGINT ended the wait): the
// log would be empty, which a reader takes for a recording of nothing; none is left at --out.
[[noreturn]] void fail_without_scans(const RecordArguments& arguments, const DeviceSource& source,
                                     const std::string& last_problem, double waited_s) {
  std::error_code ignored;
  std::filesystem::remove(arguments.out, ignored);
  char text[64];
  std::snprintf(text, sizeof(text), " in %.1f s", waited_s);
  std::string message = "no scan came from " + arguments.sensor + text;
  const std::size_t failed = source.statistics().failed_attempts;
  // A source that gave up has said why on stderr already.
  if (!source.failure() && !last_problem.empty()) {
    message += " (" + std::to_string(failed) + " failed connection attempt" +
               (failed == 1 ? "" : "s") + ", the last: " + last_problem + ")";
  }
  throw CommandFailed(kTaskFailed, message + "; no log written to " + arguments.out);
}

// A device event's problem without what the source does next ("; retrying in 1 s").
std::string problem_of(const DeviceEvent& event) {
  if (event.kind == DeviceEvent::Kind::kConnected) return {};
  if (event.kind == DeviceEvent::Kind::kWarning) return event.message;
  return event.message.substr(0, event.message.rfind("; "));
}

void show_progress(LiveConsole& console, const std::string& sensor, std::size_t scans,
                   double elapsed_s, std::size_t reconnections) {
  char text[160];
  std::snprintf(text, sizeof(text), "recording %s: %zu scans, %.1f scans/s, %zu reconnections",
                sensor.c_str(), scans, elapsed_s > 0 ? scans / elapsed_s : 0.0, reconnections);
  console.status(text);
}

void run_record(const RecordArguments& arguments) {
  check_record_arguments(arguments);
  const DeviceOptions options = arguments.config.load(DeviceOptions{});
  const SensorUri uri = parse_sensor_uri(arguments.sensor);
  const std::atomic<bool>& stop = install_stop_signals();
  LiveConsole console(!arguments.quiet);
  const std::unique_ptr<LogAppender> log_file =
      open_log_appender(arguments.out, arguments.flush_interval_s,
                        "recorded by laserslam record --sensor " + arguments.sensor +
                            (arguments.imu.empty() ? "" : " --imu " + arguments.imu));
  LogAppender& log = *log_file;
  GrowingLog imu_log(arguments.imu);
  std::optional<ImuLogFollower> imu;
  if (!arguments.imu.empty()) imu.emplace(imu_log);
  std::string last_problem;  // the device's last warning, for the message when no scan came
  DeviceSource source(
      open_device(uri, options), options.reconnect,
      [&console, &last_problem](const DeviceEvent& e) {
        if (std::string problem = problem_of(e); !problem.empty()) last_problem = problem;
        console.event(e);
      },
      &stop);
  const double start = steady_seconds();
  if (arguments.duration_s > 0.0) source.set_end_time(start + arguments.duration_s);
  std::size_t scans = 0;
  double last_scan_s = -1e300;
  while (arguments.max_scans == 0 || scans < arguments.max_scans) {
    auto measurement = source.next();
    if (!measurement) break;
    last_scan_s = timestamp_of(*measurement);
    if (imu) {
      for (const ImuSample& sample : imu->take_until(last_scan_s)) log.append(sample);
    }
    log.append(*measurement);
    ++scans;
    show_progress(console, arguments.sensor, scans, steady_seconds() - start,
                  source.statistics().lost_links);
  }
  source.close();
  if (scans == 0) {
    log.close();
    console.finish();
    fail_without_scans(arguments, source, last_problem, steady_seconds() - start);
  }
  const std::size_t imu_samples = imu ? finish_imu(*imu, last_scan_s, arguments, log, console) : 0;
  log.close();
  console.finish();
  if (!arguments.quiet) {
    std::printf("%zu scans from %s", scans, arguments.sensor.c_str());
    if (imu) std::printf(" and %zu IMU samples from %s", imu_samples, arguments.imu.c_str());
    std::printf(" written to %s\n", arguments.out.c_str());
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
      "record",
      "Record a live laser scanner (LMS1xx, LMS200, URG/UST) to a CARMEN or ROS 2 MCAP log");
  command
      ->add_option("--sensor", arguments->sensor,
                   "Sensor URI: lms1xx://HOST[:PORT], lms200:///dev/TTY[?baud=38400], "
                   "urg:///dev/TTY or urg://HOST[:PORT] (docs/devices.md)")
      ->required();
  command
      ->add_option("--out", arguments->out,
                   "Log file to write: .mcap a ROS 2 MCAP log (sensor_msgs/LaserScan on /scan, "
                   "sensor_msgs/Imu on /imu), else a CARMEN log (.clf)")
      ->required();
  command->add_option("--imu", arguments->imu,
                      "An IMU logger's CARMEN log while it is being written (plain text, read as "
                      "it grows): its IMU samples go into --out in time order with the scans");
  command->add_option("--imu-wait", arguments->imu_wait_s,
                      "With --imu: seconds to wait at the end for the IMU log to pass the last "
                      "scan (default 1)");
  command->add_option("--duration", arguments->duration_s, "Stop after this many seconds");
  command->add_option("--max-scans", arguments->max_scans, "Stop after this many scans");
  command->add_option("--flush-interval", arguments->flush_interval_s,
                      "Seconds between writes of the buffered records (default 0.5)");
  arguments->config.add_to(*command);
  command->add_flag("--quiet", arguments->quiet, "No progress line or summary");
  command->callback([arguments] { run_record(*arguments); });
}

}  // namespace laserslam::cli

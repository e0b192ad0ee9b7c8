#include "live_slam.h"

#include <cstdio>

#include "cli.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "live.h"

namespace laserslam::cli {

void LiveArguments::add_to(CLI::App& command) {
  command.add_option("--sensor", sensor,
                     "Run live on a laser scanner instead of a log: lms1xx://HOST[:PORT], "
                     "lms200:///dev/TTY, urg:///dev/TTY, urg://HOST[:PORT] (docs/devices.md)");
  command.add_option("--duration", duration_s, "With --sensor: stop after this many seconds");
  command.add_option("--max-scans", live.max_scans, "With --sensor: stop after this many scans");
  command.add_option("--snapshot-interval", live.snapshot_interval_s,
                     "With --sensor: seconds between map snapshots (snapshot.pgm/yaml/png)");
  command.add_option("--device-set", device_overrides,
                     "With --sensor: a device option, e.g. --device-set reconnect.max_attempts=3");
}

void run_live_slam(const LiveArguments& arguments, SlamJobOptions options, const std::string& out,
                   bool quiet) {
  DeviceOptions device_options;
  for (const auto& assignment : arguments.device_overrides) set_option(device_options, assignment);
  device_options.validate();
  arguments.live.validate();
  // A laser alone brings no odometry.
  options.slam.motion_source = MotionSource::kNone;
  options.validate();
  const SensorUri uri = parse_sensor_uri(arguments.sensor);
  const OutputDirectory output_directory(out);
  const std::filesystem::path recording = std::filesystem::path(out) / "input.clf";
  const std::atomic<bool>& stop = install_stop_signals();
  LiveConsole console(!quiet);
  DeviceSource source(
      open_device(uri, device_options), device_options.reconnect,
      [&console](const DeviceEvent& e) { console.event(e); }, &stop);
  const double start = monotonic_seconds();
  if (arguments.duration_s > 0.0) source.set_end_time(start + arguments.duration_s);
  const LiveSlamStatistics live = run_live_front_end(
      source, options, arguments.live, out, recording, [&](const LiveSlamProgress& p) {
        const double elapsed = monotonic_seconds() - start;
        char text[200];
        std::snprintf(
            text, sizeof(text), "slam %s: %zu scans, %.1f scans/s, %zu dropped, map %.0f x %.0f m",
            arguments.sensor.c_str(), p.received, elapsed > 0 ? p.processed / elapsed : 0.0,
            p.dropped, p.map_width_m, p.map_height_m);
        console.status(text);
      });
  source.close();
  console.finish();
  if (live.received == 0) {
    throw CommandFailed(kTaskFailed,
                        source.failure().value_or("no scan arrived") + " (nothing to map)");
  }
  // The back end works from the recording: every output as `slam --log input.clf` makes it.
  const std::string log = recording.string();
  const SourceOpener open = [log] { return open_log(log); };
  ProgressReporter progress("slam (back end)", "scans", !quiet);
  SlamJobResult result = run_slam_job(open, options, std::nullopt, progress.callback());
  progress.finish();
  result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
  result.metrics.set("live_scans_received", static_cast<double>(live.received));
  result.metrics.set("live_scans_processed", static_cast<double>(live.processed));
  result.metrics.set("live_scans_dropped", static_cast<double>(live.dropped));
  result.metrics.set("live_snapshots", static_cast<double>(live.snapshots));
  result.metrics.set("live_latency_median_s", percentile(live.latencies_s, 0.5));
  result.metrics.set("live_latency_p99_s", percentile(live.latencies_s, 0.99));
  result.metrics.set("live_wall_time_s", live.wall_s);
  write_slam_job_outputs(out, result, options, open);
  if (!quiet) {
    std::printf(
        "%zu scans received, %zu processed live (%zu dropped), %zu after the back end; "
        "outputs in %s\n",
        live.received, live.processed, live.dropped, result.statistics.scans, out.c_str());
  }
  if (source.failure()) throw CommandFailed(kTaskFailed, *source.failure());
}

}  // namespace laserslam::cli

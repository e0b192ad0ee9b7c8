#include "live_slam.h"

#include <cstdio>

#include "cli.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"

namespace laserslam::cli {

void LiveArguments::add_to(CLI::App& command, bool snapshots) {
  command.add_option("--sensor", sensor,
                     "Run live on a laser scanner instead of a log: lms1xx://HOST[:PORT], "
                     "lms200:///dev/TTY, urg:///dev/TTY, urg://HOST[:PORT] (docs/devices.md)");
  command.add_option("--duration", duration_s, "With --sensor: stop after this many seconds");
  command.add_option("--max-scans", live.max_scans, "With --sensor: stop after this many scans");
  if (snapshots) {
    command.add_option("--snapshot-interval", live.snapshot_interval_s,
                       "With --sensor: seconds between map snapshots (snapshot.pgm/yaml/png)");
    // navigate takes no such options: its control loop takes the newest scan each cycle.
    command.add_option("--queue", live.queue_scans,
                       "With --sensor: scans that may wait for the filter before the oldest is "
                       "dropped (default 25: the scans during a filter update wait for it)");
  }
  command.add_option("--device-set", device_overrides,
                     "With --sensor: a device option, e.g. --device-set reconnect.max_attempts=3");
}

LiveDevice::LiveDevice(const LiveArguments& arguments, bool quiet, const DeviceOptions& defaults)
    : sensor_(arguments.sensor),
      options_(defaults),
      stop_(&install_stop_signals()),
      console_(!quiet) {
  for (const auto& assignment : arguments.device_overrides) set_option(options_, assignment);
  options_.validate();
  arguments.live.validate();
  const SensorUri uri = parse_sensor_uri(arguments.sensor);
  options_ = apply_uri_options(uri, options_);
  source_ = std::make_unique<DeviceSource>(
      open_device(uri, options_), options_.reconnect,
      [this](const DeviceEvent& e) { console_.event(e); }, stop_);
  start_s_ = steady_seconds();
  if (arguments.duration_s > 0.0) source_->set_end_time(start_s_ + arguments.duration_s);
}

void LiveDevice::status(const std::string& what, const LiveSlamProgress& p) {
  if (!console_.status_due()) return;
  const auto [map_width_m, map_height_m] = map_size_m(p);
  const double elapsed = steady_seconds() - start_s_;
  char text[240];
  std::snprintf(text, sizeof(text),
                "%s %s: %zu scans, %.1f scans/s, %zu dropped, map %.0f x %.0f m", what.c_str(),
                sensor_.c_str(), p.received,
                elapsed > 0 ? static_cast<double>(p.processed) / elapsed : 0.0, p.dropped,
                map_width_m, map_height_m);
  console_.status(text);
}

void run_live_slam(const LiveArguments& arguments, SlamJobOptions options, const std::string& out,
                   bool quiet) {
  // A laser alone brings no odometry.
  options.slam.motion_source = MotionSource::kNone;
  options.validate();
  const OutputDirectory output_directory(out);
  const std::filesystem::path recording = std::filesystem::path(out) / "input.clf";
  LiveDevice device(arguments, quiet);
  const LiveSlamStatistics live =
      run_live_front_end(device.source(), options, arguments.live, out, recording,
                         [&](const LiveSlamProgress& p) { device.status("slam", p); });
  device.source().close();
  device.console().finish();
  if (live.received == 0) {
    throw CommandFailed(
        kTaskFailed, device.source().failure().value_or("no scan arrived") + " (nothing to map)");
  }
  // The back end works from the recording: every output as `slam --log input.clf` makes it.
  const std::string log = recording.string();
  const SourceOpener open = [log] { return open_log(log); };
  ProgressReporter progress("slam (back end)", "scans", !quiet);
  SlamJobResult result = run_slam_job(open, options, std::nullopt, progress.callback());
  progress.finish();
  result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
  set_live_metrics(result.metrics, live);
  write_slam_job_outputs(out, result, options, open);
  if (!quiet) {
    std::printf(
        "%zu scans received, %zu processed live (%zu dropped), %zu after the back end; "
        "outputs in %s\n",
        live.received, live.processed, live.dropped, result.scans, out.c_str());
  }
  if (device.source().failure()) throw CommandFailed(kTaskFailed, *device.source().failure());
}

}  // namespace laserslam::cli

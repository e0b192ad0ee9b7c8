#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "laserslam/pipelines/live/live_slam.h"
#include "live.h"

namespace laserslam::cli {

// `slam --sensor URI` (and headslam, navigate): the options of a live run.
struct LiveArguments {
  std::string sensor;
  double duration_s = 0.0;
  LiveSlamOptions live;
  std::vector<std::string> device_overrides;  // --device-set key=value (DeviceOptions)

  void add_to(CLI::App& command, bool snapshots = true);
  bool enabled() const { return !sensor.empty(); }
};

// The scanner of a live run: its options (`defaults`, then --device-set, then the URI's query),
// its driver as a DeviceSource reporting on the console, SIGINT/SIGTERM as the stop request,
// --duration as the end time.
class LiveDevice {
 public:
  LiveDevice(const LiveArguments& arguments, bool quiet, const DeviceOptions& defaults = {});
  DeviceSource& source() { return *source_; }
  LiveConsole& console() { return console_; }
  const std::atomic<bool>& stop() const { return *stop_; }
  const DeviceOptions& options() const { return options_; }
  // The progress line: "WHAT SENSOR: N scans, R scans/s, D dropped, map W x H m".
  void status(const std::string& what, const LiveSlamProgress& progress);

 private:
  std::string sensor_;
  DeviceOptions options_;
  const std::atomic<bool>* stop_;
  LiveConsole console_;
  std::unique_ptr<DeviceSource> source_;
  double start_s_;
};

// Runs the live front end (recording to OUT/input.clf, snapshots), then the back end on the
// recording, writing every output `slam --log OUT/input.clf` writes, plus the live_* metrics.
void run_live_slam(const LiveArguments& arguments, SlamJobOptions options, const std::string& out,
                   bool quiet);

}  // namespace laserslam::cli

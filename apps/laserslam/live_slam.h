#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "laserslam/pipelines/live_slam.h"

namespace laserslam::cli {

// `slam --sensor URI`: the options of a live run.
struct LiveArguments {
  std::string sensor;
  double duration_s = 0.0;
  LiveSlamOptions live;
  std::vector<std::string> device_overrides;  // --device-set key=value (DeviceOptions)

  void add_to(CLI::App& command);
  bool enabled() const { return !sensor.empty(); }
};

// Runs the live front end (recording to OUT/input.clf, snapshots), then the back end on the
// recording, writing every output `slam --log OUT/input.clf` writes, plus the live_* metrics.
void run_live_slam(const LiveArguments& arguments, SlamJobOptions options, const std::string& out,
                   bool quiet);

}  // namespace laserslam::cli

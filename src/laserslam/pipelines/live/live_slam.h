#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "laserslam/devices/device_source.h"
#include "laserslam/pipelines/live/live_scan_feed.h"
#include "laserslam/pipelines/live/live_snapshots.h"
#include "laserslam/pipelines/slam/slam_job.h"

namespace laserslam {

struct LiveSlamOptions {
  double snapshot_interval_s = 10.0;  // map snapshots (0: none)
  // Scans allowed to wait for the filter; beyond that the oldest waiting one is dropped, so
  // the filter works on the newest scans instead of falling behind. A filter update (after
  // linear_update_m of motion) takes 65-120 ms of CPU with 30 particles, more on a busy
  // machine, while a scan takes a few ms: 25 (0.5 s at 50 Hz) lets the scans that arrive
  // during an update wait and be taken after it; only a filter that is slower than the scanner
  // on average drops scans (bench/live_latency_runner).
  std::size_t queue_scans = 25;
  double flush_interval_s = 0.5;  // of the recording
  std::size_t max_scans = 0;      // end after this many scans received (0: no limit)

  template <typename V>
  void visit(V& v) {
    v("snapshot_interval_s", snapshot_interval_s);
    v("queue_scans", queue_scans);
    v("flush_interval_s", flush_interval_s);
    v("max_scans", max_scans);
  }
  void validate() const;
};

using LiveSlamStatistics = LiveStatistics;

// The live front end of `laserslam slam --sensor`: scans from `device` are read in a thread of
// their own and appended to `recording` (a CARMEN log, valid at every moment) as they arrive;
// the RBPF takes the newest waiting one whenever it is free (the ones it could not take are
// dropped from the filter, counted, but kept in the recording); every snapshot_interval_s the
// best particle's map is written atomically to `directory`/snapshot.{pgm,yaml,png}. Ends when
// the device source ends (stop request, end time, max_scans, gave up). The outputs of the run
// are then made by run_slam_job from the recording, exactly as `slam --log` would.
LiveSlamStatistics run_live_front_end(DeviceSource& device, const SlamJobOptions& options,
                                      const LiveSlamOptions& live,
                                      const std::filesystem::path& directory,
                                      const std::filesystem::path& recording,
                                      const std::function<void(const LiveSlamProgress&)>& progress);

}  // namespace laserslam

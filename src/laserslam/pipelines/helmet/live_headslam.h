#pragma once

#include <filesystem>
#include <functional>

#include "laserslam/devices/device_source.h"
#include "laserslam/io/growing_log.h"
#include "laserslam/pipelines/helmet/headslam_job.h"
#include "laserslam/pipelines/live/live_slam.h"

namespace laserslam {

struct LiveHeadSlamOptions {
  LiveSlamOptions live;
  // A scan waits this long for the IMU log to pass its time; then it is dropped (the IMU
  // logger stalls or lags) and a warning says so.
  double imu_wait_s = 1.0;
  void validate() const;
};

struct LiveHeadSlamStatistics {
  LiveStatistics scans;
  std::size_t imu_samples = 0;
  std::size_t scans_without_imu = 0;  // dropped after imu_wait_s
};

// The live front end of `laserslam headslam --sensor URI --imu FILE`: the scans as in
// run_live_front_end (recorded to `recording` as they arrive; the filter takes the newest and
// the ones it could not take are dropped, counted), the IMU log read as it grows and copied to
// `imu_recording`. A scan goes to HeadSlam once the IMU has passed its time (the attitude and
// the step odometry are interpolated around it), so a live run and a file run compute the same
// pose for the same scan. At the end the IMU is read on past the last recorded scan (up to
// imu_wait_s), so that the back end finds an orientation for every recorded scan.
LiveHeadSlamStatistics run_live_headslam(
    DeviceSource& device, GrowingLog& imu, const HeadSlamOptions& options,
    const LiveHeadSlamOptions& live, const std::filesystem::path& directory,
    const std::filesystem::path& recording, const std::filesystem::path& imu_recording,
    const DeviceEventCallback& events,
    const std::function<void(const LiveSlamProgress&)>& progress);

}  // namespace laserslam

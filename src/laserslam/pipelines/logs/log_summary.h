#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "laserslam/common/progress.h"
#include "laserslam/io/metrics.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct ScanGeometrySummary {
  std::size_t scans = 0;
  std::size_t beams_min = 0;
  std::size_t beams_max = 0;
  double angle_min_rad = 0.0;
  double angle_max_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_max_m = 0.0;
  std::size_t no_return_beams = 0;
  std::size_t total_beams = 0;
};

// What `laserslam info` reports about a log.
struct LogSummary {
  std::map<std::string, std::size_t> messages;  // by kind: laser, odometry, imu, gps, truth
  std::map<std::string, ScanGeometrySummary> scans_by_sensor;
  double first_timestamp_s = 0.0;
  double last_timestamp_s = 0.0;
  std::size_t time_steps_backwards = 0;  // consecutive measurements going back in time
  double odometry_path_length_m = 0.0;   // from odometry messages, else scans' odometry poses
  double laser_path_length_m = 0.0;      // from the scans' logged laser poses

  double duration_s() const { return last_timestamp_s - first_timestamp_s; }
  Metrics metrics() const;
};

LogSummary summarize_log(MeasurementSource& source, const ProgressCallback& progress = {});

}  // namespace laserslam

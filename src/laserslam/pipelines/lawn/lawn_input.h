#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/sensors/gps_fix.h"
#include "laserslam/sensors/imu_sample.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// One scan of the lawn mower's laser with the gimbal tilt in force when it was taken.
struct LawnScan {
  LaserScan scan;
  std::optional<double> tilt_rad;  // none: no gimbal angle was given before the scan
  std::string file;                // where the scan came from, for messages
  std::size_t line = 0;
};

// Everything the lawn job reads: scans (time-ordered), GPS fixes and IMU samples.
struct LawnInput {
  std::vector<LawnScan> scans;
  std::vector<GpsFix> fixes;
  std::vector<ImuSample> imu;
  std::string scans_name = "scans";  // the laser log, for messages about the scans as a whole
};

struct LawnInputOptions {
  // File names inside the input folder (as `laserslam sim --scenario lawn` writes them). Each
  // is a CARMEN log; any of them may hold any message type, so one combined log also works.
  std::string laser_log = "laser.log";
  std::string gps_log = "gps.log";
  std::string imu_log = "imu.log";
  double range_max_override_m = 0.0;  // > 0 replaces every scan's maximum range

  template <typename Visitor>
  void visit(Visitor& v) {
    v("laser_log", laser_log);
    v("gps_log", gps_log);
    v("imu_log", imu_log);
    v("range_max_override_m", range_max_override_m);
  }
  void validate() const;
};

// Reads the lawn logs from `directory`. A scan takes the tilt of the latest GIMBAL line before
// it (in time). The laser log must exist; the GPS and IMU logs may be absent when the laser log
// carries those messages. Throws InputError naming file and line for malformed lines, for time
// going backwards within a file, or for a folder without scans.
LawnInput read_lawn_input(const std::filesystem::path& directory, const LawnInputOptions& options);

// The same from any measurement source (e.g. the simulator, in memory): scans are named by the
// source and their index. Throws InputError when the source holds no scans.
LawnInput collect_lawn_input(MeasurementSource& source);

}  // namespace laserslam

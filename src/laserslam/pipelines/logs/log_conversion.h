#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "laserslam/common/progress.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct LogConversionResult {
  std::map<std::string, std::size_t> messages;  // by topic
  std::size_t skipped = 0;                      // measurements ROS 2 has no message for
  std::uint64_t chunks = 0;
};

// Writes a log (any source: CARMEN, ROS 1 bag, ...) as a ROS 2 MCAP file (Ros2LogWriter: standard
// definitions, zstd chunks, full summary). The file appears whole or not at all.
LogConversionResult convert_log_to_mcap(MeasurementSource& source, const std::filesystem::path& out,
                                        const ProgressCallback& progress = {});

// The same as a rosbag2 bag folder: `folder`/<name>_0.mcap and the metadata.yaml that
// `ros2 bag info` and `ros2 bag play` read (version 5, storage mcap).
LogConversionResult convert_log_to_rosbag2(MeasurementSource& source,
                                           const std::filesystem::path& folder,
                                           const ProgressCallback& progress = {});

}  // namespace laserslam

#pragma once

#include <memory>
#include <string>

#include "laserslam/io/bag_reader.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct LogSourceOptions {
  // CARMEN logs. carmen.range_max_override_m and carmen.range_min_m (the CLI's --range-max)
  // apply to the scans of bags too.
  CarmenReaderOptions carmen;
  // ROS bags: the topics to read (empty: the one topic of that type; an error lists them when
  // there are several) and the frames.
  std::string scan_topic;
  std::string odom_topic;
  std::string imu_topic;
  std::string gps_topic;
  BagReaderOptions bag;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("carmen", carmen);
    v("scan_topic", scan_topic);
    v("odom_topic", odom_topic);
    v("imu_topic", imu_topic);
    v("gps_topic", gps_topic);
    v("bag", bag);
  }
  void validate() const;
};

// The log formats open_log reads, for help texts and messages.
inline constexpr const char* kLogFormats =
    "CARMEN (plain or .gz), ROS 1 bag, ROS 2 bag (MCAP, .db3, or a rosbag2 folder)";

// Opens a laser log, choosing the reader by the file's content (not its name): a ROS 1 bag
// (starts with "#ROSBAG V"), a ROS 2 bag (an MCAP file, an SQLite .db3, or a rosbag2 folder with
// metadata.yaml) or a CARMEN log (plain or gzip). Anything else (a binary file that is none of
// these) is refused: InputError "not a laser log".
std::unique_ptr<MeasurementSource> open_log(const std::string& path,
                                            const LogSourceOptions& options = {});

}  // namespace laserslam

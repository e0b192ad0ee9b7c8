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
  BagReaderOptions bag;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("carmen", carmen);
    v("scan_topic", scan_topic);
    v("odom_topic", odom_topic);
    v("imu_topic", imu_topic);
    v("bag", bag);
  }
  void validate() const;
};

// Opens a laser log, choosing the reader by the file's content (not its name): a ROS 1 bag
// (starts with "#ROSBAG V") or a CARMEN log (plain or gzip).
std::unique_ptr<MeasurementSource> open_log(const std::string& path,
                                            const LogSourceOptions& options = {});

}  // namespace laserslam

#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "laserslam/io/log_appender.h"
#include "laserslam/io/mcap_writer.h"
#include "laserslam/io/ros2_log_writer.h"

namespace laserslam {

// A ROS 2 MCAP log written while it is being recorded: the measurements as Ros2LogWriter writes
// them (scans as sensor_msgs/msg/LaserScan on /scan, IMU on /imu, odometry on /odom; the
// definitions the bag readers read), one zstd chunk per flush interval, each written whole and
// followed by its message indexes. A file cut off by a kill ends after its last whole chunk,
// which MessageReader streams (and `mcap recover` mends); close() writes the summary and footer.
// Unlike run.mcap there is no temporary file: a recording must be visible while it grows.
class McapLogAppender final : public LogAppender {
 public:
  McapLogAppender(std::filesystem::path path, double flush_interval_s,
                  const std::string& comment = {});
  ~McapLogAppender() override;
  McapLogAppender(const McapLogAppender&) = delete;
  McapLogAppender& operator=(const McapLogAppender&) = delete;

  void append(const Measurement& measurement) override;
  void flush() override;
  void close() override;

 private:
  std::filesystem::path path_;
  double flush_interval_s_;
  std::ofstream file_;
  mcap::Writer writer_;
  Ros2LogWriter ros_;
  double last_flush_s_ = 0.0;
  bool closed_ = false;
};

}  // namespace laserslam

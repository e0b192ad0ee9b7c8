#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "laserslam/io/mcap_writer.h"
#include "laserslam/io/ros2_message_writer.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct Ros2LogWriterOptions {
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
};

// Writes laserslam's measurements as the ROS 2 topics a robot would record, into an MCAP file
// (mcap::Writer) with the standard definitions (ros2_definition):
//   scans → sensor_msgs/msg/LaserScan on /scan (the first laser; others /scan_<name>), each
//     preceded by tf base_link → its laser frame when the mounting changes, and followed by
//     nav_msgs/msg/Odometry on /odom at its stamp when it carries an odometry pose, so that a
//     reader interpolating odometry at the scan's stamp gets that very pose back;
//   odometry → /odom, IMU → /imu (sensor_msgs/msg/Imu), GPS → /gps/fix (NavSatFix), true poses
//     → /ground_truth (Odometry in the map frame); gimbal states are not written (counted).
// Maps and paths (the run.mcap of a mapping command) go on /map and /trajectory.
class Ros2LogWriter {
 public:
  explicit Ros2LogWriter(mcap::Writer& writer, Ros2LogWriterOptions options = {});

  void write(const Measurement& measurement);
  void write_map(const OccupancyGridMessage& grid, const std::string& topic = "/map");
  void write_path(double stamp_s, const Trajectory& poses,
                  const std::string& topic = "/trajectory");
  void write_transforms(const std::vector<FrameTransform>& transforms,
                        const std::string& topic = "/tf");
  std::size_t skipped() const { return skipped_; }

 private:
  std::uint16_t channel(const std::string& topic, const std::string& type);
  void write_scan(const LaserScan& scan);

  mcap::Writer& writer_;
  Ros2LogWriterOptions options_;
  std::map<std::string, std::uint16_t> schemas_;    // by type
  std::map<std::string, std::uint16_t> channels_;   // by topic
  std::map<std::string, std::string> scan_topics_;  // sensor → topic
  std::map<std::string, Pose2> published_offsets_;  // laser frame → last mounting on /tf
  std::size_t skipped_ = 0;
};

// The topic and frame a laser's scans get: FLASER (or the first laser) /scan and "laser", a name
// that is a topic already stays, others /scan_<name> and laser_<name> (lower case).
std::string scan_topic_for(const std::string& sensor, bool first);
std::string laser_frame_for(const std::string& topic);

}  // namespace laserslam

#include "laserslam/io/ros2_log_writer.h"

#include <algorithm>
#include <cctype>

#include "laserslam/io/ros2_definitions.h"

namespace laserslam {
namespace {

constexpr const char* kLaserScan = "sensor_msgs/msg/LaserScan";
constexpr const char* kOdometry = "nav_msgs/msg/Odometry";
constexpr const char* kTf = "tf2_msgs/msg/TFMessage";

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

std::string scan_topic_for(const std::string& sensor, bool first) {
  if (!sensor.empty() && sensor.front() == '/') return sensor;
  if (sensor == "FLASER" || first) return "/scan";
  return "/scan_" + lower(sensor);
}

std::string laser_frame_for(const std::string& topic) {
  if (topic == "/scan") return "laser";
  std::string frame = topic.substr(1);
  std::replace(frame.begin(), frame.end(), '/', '_');
  return frame == "scan" ? "laser" : "laser_" + frame;
}

Ros2LogWriter::Ros2LogWriter(mcap::Writer& writer, Ros2LogWriterOptions options)
    : writer_(writer), options_(std::move(options)) {}

std::uint16_t Ros2LogWriter::channel(const std::string& topic, const std::string& type) {
  const auto found = channels_.find(topic);
  if (found != channels_.end()) return found->second;
  auto schema = schemas_.find(type);
  if (schema == schemas_.end())
    schema =
        schemas_.emplace(type, writer_.add_schema(type, "ros2msg", ros2_definition(type))).first;
  const std::uint16_t id = writer_.add_channel(schema->second, topic, "cdr");
  channels_.emplace(topic, id);
  return id;
}

void Ros2LogWriter::write(const Measurement& measurement) {
  if (const auto* scan = std::get_if<LaserScan>(&measurement)) {
    write_scan(*scan);
  } else if (const auto* odometry = std::get_if<Odometry>(&measurement)) {
    writer_.write(channel("/odom", kOdometry), stamp_ns(odometry->timestamp_s),
                  encode_odometry(*odometry, options_.odom_frame, options_.base_frame));
  } else if (const auto* imu = std::get_if<ImuSample>(&measurement)) {
    writer_.write(channel("/imu", "sensor_msgs/msg/Imu"), stamp_ns(imu->timestamp_s),
                  encode_imu(*imu, "imu"));
  } else if (const auto* fix = std::get_if<GpsFix>(&measurement)) {
    writer_.write(channel("/gps/fix", "sensor_msgs/msg/NavSatFix"), stamp_ns(fix->timestamp_s),
                  encode_nav_sat_fix(*fix, "gps"));
  } else if (const auto* truth = std::get_if<TruePose>(&measurement)) {
    Odometry pose;
    pose.timestamp_s = truth->timestamp_s;
    pose.pose = truth->pose;
    writer_.write(channel("/ground_truth", kOdometry), stamp_ns(truth->timestamp_s),
                  encode_odometry(pose, options_.map_frame, options_.base_frame));
  } else {
    ++skipped_;
  }
}

void Ros2LogWriter::write_scan(const LaserScan& scan) {
  auto topic = scan_topics_.find(scan.sensor);
  if (topic == scan_topics_.end())
    topic =
        scan_topics_.emplace(scan.sensor, scan_topic_for(scan.sensor, scan_topics_.empty())).first;
  const std::string frame = laser_frame_for(topic->second);
  const std::uint64_t stamp = stamp_ns(scan.timestamp_s);
  const auto published = published_offsets_.find(frame);
  if (published == published_offsets_.end() ||
      !(published->second.translation() == scan.laser_offset.translation() &&
        published->second.theta() == scan.laser_offset.theta())) {
    writer_.write(channel("/tf", kTf), stamp,
                  encode_tf_message({{scan.timestamp_s, options_.base_frame, frame,
                                      isometry_of(scan.laser_offset)}}));
    published_offsets_[frame] = scan.laser_offset;
  }
  writer_.write(channel(topic->second, kLaserScan), stamp, encode_laser_scan(scan, frame));
  if (scan.odometry_pose) {
    Odometry odometry;
    odometry.timestamp_s = scan.timestamp_s;
    odometry.pose = *scan.odometry_pose;
    writer_.write(channel("/odom", kOdometry), stamp,
                  encode_odometry(odometry, options_.odom_frame, options_.base_frame));
  }
}

void Ros2LogWriter::write_map(const OccupancyGridMessage& grid, const std::string& topic) {
  writer_.write(channel(topic, "nav_msgs/msg/OccupancyGrid"), stamp_ns(grid.stamp_s),
                encode_occupancy_grid(grid));
}

void Ros2LogWriter::write_path(double stamp_s, const Trajectory& poses, const std::string& topic) {
  writer_.write(channel(topic, "nav_msgs/msg/Path"), stamp_ns(stamp_s),
                encode_path(stamp_s, options_.map_frame, poses));
}

void Ros2LogWriter::write_transforms(const std::vector<FrameTransform>& transforms,
                                     const std::string& topic) {
  if (transforms.empty()) return;
  writer_.write(channel(topic, kTf), stamp_ns(transforms.front().stamp_s),
                encode_tf_message(transforms));
}

}  // namespace laserslam

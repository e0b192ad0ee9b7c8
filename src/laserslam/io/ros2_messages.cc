#include "laserslam/io/ros2_messages.h"

namespace laserslam {
namespace {

RosHeader header_from(const MsgValue& header) {
  RosHeader h;
  const MsgValue& stamp = header["stamp"];
  h.stamp_s = static_cast<double>(stamp["sec"].integer()) +
              1e-9 * static_cast<double>(stamp["nanosec"].unsigned_integer());
  h.frame_id = header["frame_id"].text();
  return h;
}

Eigen::Vector3d vector3_from(const MsgValue& v) {
  return {v["x"].number(), v["y"].number(), v["z"].number()};
}

Eigen::Quaterniond quaternion_from(const MsgValue& q) {
  return {q["w"].number(), q["x"].number(), q["y"].number(), q["z"].number()};
}

}  // namespace

RosLaserScan laser_scan_from(const MsgValue& message) {
  RosLaserScan m;
  m.header = header_from(message["header"]);
  m.angle_min = static_cast<float>(message["angle_min"].number());
  m.angle_max = static_cast<float>(message["angle_max"].number());
  m.angle_increment = static_cast<float>(message["angle_increment"].number());
  m.time_increment = static_cast<float>(message["time_increment"].number());
  m.scan_time = static_cast<float>(message["scan_time"].number());
  m.range_min = static_cast<float>(message["range_min"].number());
  m.range_max = static_cast<float>(message["range_max"].number());
  m.ranges = message["ranges"].floats();
  m.intensities = message["intensities"].floats();
  return m;
}

RosOdometry odometry_from(const MsgValue& message) {
  RosOdometry m;
  m.header = header_from(message["header"]);
  m.child_frame_id = message["child_frame_id"].text();
  const MsgValue& pose = message["pose"]["pose"];
  m.position = vector3_from(pose["position"]);
  m.orientation = quaternion_from(pose["orientation"]);
  const MsgValue& twist = message["twist"]["twist"];
  m.linear_velocity = vector3_from(twist["linear"]);
  m.angular_velocity = vector3_from(twist["angular"]);
  return m;
}

std::vector<RosTransform> tf_message_from(const MsgValue& message) {
  const MsgValue& transforms = message["transforms"];
  std::vector<RosTransform> out;
  out.reserve(transforms.size());
  for (const MsgValue& t : transforms.items()) {
    RosTransform transform;
    transform.header = header_from(t["header"]);
    transform.child_frame_id = t["child_frame_id"].text();
    transform.translation = vector3_from(t["transform"]["translation"]);
    transform.rotation = quaternion_from(t["transform"]["rotation"]);
    out.push_back(std::move(transform));
  }
  return out;
}

RosImu imu_from(const MsgValue& message) {
  RosImu m;
  m.header = header_from(message["header"]);
  m.orientation = quaternion_from(message["orientation"]);
  const std::vector<double> covariance = message["orientation_covariance"].doubles();
  for (std::size_t i = 0; i < m.orientation_covariance.size() && i < covariance.size(); ++i)
    m.orientation_covariance[i] = covariance[i];
  m.angular_velocity = vector3_from(message["angular_velocity"]);
  m.linear_acceleration = vector3_from(message["linear_acceleration"]);
  return m;
}

RosNavSatFix nav_sat_fix_from(const MsgValue& message) {
  RosNavSatFix m;
  m.header = header_from(message["header"]);
  m.status = static_cast<int>(message["status"]["status"].integer());
  m.latitude_deg = message["latitude"].number();
  m.longitude_deg = message["longitude"].number();
  m.altitude_m = message["altitude"].number();
  const std::vector<double> covariance = message["position_covariance"].doubles();
  for (std::size_t i = 0; i < m.position_covariance.size() && i < covariance.size(); ++i)
    m.position_covariance[i] = covariance[i];
  m.position_covariance_type = static_cast<int>(message["position_covariance_type"].integer());
  return m;
}

}  // namespace laserslam

#include "laserslam/io/ros_messages.h"

#include <cmath>
#include <cstring>

#include "laserslam/io/ros_msg_schema.h"

namespace laserslam {
namespace {

// Reads a serialised ROS message front to back.
class Cursor {
 public:
  Cursor(std::string_view bytes, const char* type) : bytes_(bytes), type_(type) {}

  template <typename T>
  T scalar(const char* field) {
    need(sizeof(T), field);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));  // ROS and x86/ARM are little-endian
    at_ += sizeof(T);
    return value;
  }
  std::string string(const char* field) {
    const auto length = scalar<std::uint32_t>(field);
    need(length, field);
    std::string value(bytes_.substr(at_, length));
    at_ += length;
    return value;
  }
  std::vector<float> floats(const char* field) {
    const auto count = scalar<std::uint32_t>(field);
    if (count > (bytes_.size() - at_) / sizeof(float))
      fail(field, "array of " + std::to_string(count));
    std::vector<float> values(count);
    if (count > 0) std::memcpy(values.data(), bytes_.data() + at_, count * sizeof(float));
    at_ += count * sizeof(float);
    return values;
  }
  Eigen::Vector3d vector3(const char* field) {
    const double x = scalar<double>(field);
    const double y = scalar<double>(field);
    return {x, y, scalar<double>(field)};
  }
  Eigen::Quaterniond quaternion(const char* field) {
    const double x = scalar<double>(field);
    const double y = scalar<double>(field);
    const double z = scalar<double>(field);
    return {scalar<double>(field), x, y, z};
  }
  void skip_doubles(std::size_t count, const char* field) {
    need(count * sizeof(double), field);
    at_ += count * sizeof(double);
  }
  RosHeader header() {
    RosHeader header;
    header.seq = scalar<std::uint32_t>("header.seq");
    const auto sec = scalar<std::uint32_t>("header.stamp");
    const auto nsec = scalar<std::uint32_t>("header.stamp");
    header.stamp_s = static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
    header.frame_id = string("header.frame_id");
    return header;
  }
  void finish() const {
    if (at_ != bytes_.size()) {
      throw RosDecodeError(std::string(type_) + ": " + std::to_string(bytes_.size() - at_) +
                           " bytes left over after the last field");
    }
  }

 private:
  void need(std::size_t count, const char* field) const {
    if (count > bytes_.size() - at_) fail(field, std::to_string(count) + " bytes");
  }
  [[noreturn]] void fail(const char* field, const std::string& wanted) const {
    throw RosDecodeError(std::string(type_) + ": message ends in field " + field + " (needs " +
                         wanted + " at byte " + std::to_string(at_) + " of " +
                         std::to_string(bytes_.size()) + ")");
  }

  std::string_view bytes_;
  const char* type_;
  std::size_t at_ = 0;
};

}  // namespace

RosLaserScan decode_laser_scan(std::string_view bytes) {
  Cursor in(bytes, "sensor_msgs/LaserScan");
  RosLaserScan m;
  m.header = in.header();
  m.angle_min = in.scalar<float>("angle_min");
  m.angle_max = in.scalar<float>("angle_max");
  m.angle_increment = in.scalar<float>("angle_increment");
  m.time_increment = in.scalar<float>("time_increment");
  m.scan_time = in.scalar<float>("scan_time");
  m.range_min = in.scalar<float>("range_min");
  m.range_max = in.scalar<float>("range_max");
  m.ranges = in.floats("ranges");
  m.intensities = in.floats("intensities");
  in.finish();
  return m;
}

RosOdometry decode_odometry(std::string_view bytes) {
  Cursor in(bytes, "nav_msgs/Odometry");
  RosOdometry m;
  m.header = in.header();
  m.child_frame_id = in.string("child_frame_id");
  m.position = in.vector3("pose.pose.position");
  m.orientation = in.quaternion("pose.pose.orientation");
  in.skip_doubles(36, "pose.covariance");
  m.linear_velocity = in.vector3("twist.twist.linear");
  m.angular_velocity = in.vector3("twist.twist.angular");
  in.skip_doubles(36, "twist.covariance");
  in.finish();
  return m;
}

std::vector<RosTransform> decode_tf_message(std::string_view bytes) {
  Cursor in(bytes, "tf2_msgs/TFMessage");
  const auto count = in.scalar<std::uint32_t>("transforms");
  std::vector<RosTransform> transforms;
  // Each transform takes at least 72 bytes: no reservation beyond what the bytes can hold.
  transforms.reserve(std::min<std::size_t>(count, bytes.size() / 72));
  for (std::uint32_t i = 0; i < count; ++i) {
    RosTransform t;
    t.header = in.header();
    t.child_frame_id = in.string("child_frame_id");
    t.translation = in.vector3("transform.translation");
    t.rotation = in.quaternion("transform.rotation");
    transforms.push_back(std::move(t));
  }
  in.finish();
  return transforms;
}

RosImu decode_imu(std::string_view bytes) {
  Cursor in(bytes, "sensor_msgs/Imu");
  RosImu m;
  m.header = in.header();
  m.orientation = in.quaternion("orientation");
  for (double& value : m.orientation_covariance)
    value = in.scalar<double>("orientation_covariance");
  m.angular_velocity = in.vector3("angular_velocity");
  in.skip_doubles(9, "angular_velocity_covariance");
  m.linear_acceleration = in.vector3("linear_acceleration");
  in.skip_doubles(9, "linear_acceleration_covariance");
  in.finish();
  return m;
}

RosNavSatFix decode_nav_sat_fix(std::string_view bytes) {
  Cursor in(bytes, "sensor_msgs/NavSatFix");
  RosNavSatFix m;
  m.header = in.header();
  m.status = in.scalar<std::int8_t>("status.status");
  in.scalar<std::uint16_t>("status.service");
  m.latitude_deg = in.scalar<double>("latitude");
  m.longitude_deg = in.scalar<double>("longitude");
  m.altitude_m = in.scalar<double>("altitude");
  for (double& value : m.position_covariance) value = in.scalar<double>("position_covariance");
  m.position_covariance_type = in.scalar<std::uint8_t>("position_covariance_type");
  in.finish();
  return m;
}

RosMessageKind ros_message_kind(std::string_view type_name) {
  const std::string type = normalized_type_name(type_name);
  if (type == "sensor_msgs/NavSatFix") return RosMessageKind::kNavSatFix;
  if (type == "sensor_msgs/LaserScan") return RosMessageKind::kLaserScan;
  if (type == "nav_msgs/Odometry") return RosMessageKind::kOdometry;
  if (type == "tf2_msgs/TFMessage" || type == "tf/tfMessage") return RosMessageKind::kTf;
  if (type == "sensor_msgs/Imu") return RosMessageKind::kImu;
  return RosMessageKind::kOther;
}

std::string_view ros_message_md5(RosMessageKind kind) {
  switch (kind) {
    case RosMessageKind::kLaserScan:
      return "90c7ef2dc6895d81024acba2ac42f369";
    case RosMessageKind::kOdometry:
      return "cd5e73d190d741a2f92e81eda573aca7";
    case RosMessageKind::kTf:
      return "94810edda583a504dfda3829e70d7eec";
    case RosMessageKind::kImu:
      return "6a62c6daae103f4ff57a132d6f95cec2";
    case RosMessageKind::kNavSatFix:
      return "2d3a8cd499b9b4a0249fb98fd05cfa48";
    case RosMessageKind::kOther:
      return "";
  }
  return "";
}

}  // namespace laserslam

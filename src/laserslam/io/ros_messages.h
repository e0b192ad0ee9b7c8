#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// Decoders for the ROS 1 messages laserslam reads from bags, from their serialised form
// (little-endian; strings and variable arrays prefixed by a uint32 count). Each throws
// RosDecodeError when the bytes end early or are left over.

struct RosHeader {
  std::uint32_t seq = 0;
  double stamp_s = 0.0;
  std::string frame_id;
};

// sensor_msgs/LaserScan
struct RosLaserScan {
  RosHeader header;
  float angle_min = 0, angle_max = 0, angle_increment = 0, time_increment = 0, scan_time = 0;
  float range_min = 0, range_max = 0;
  std::vector<float> ranges;
  std::vector<float> intensities;
};

// nav_msgs/Odometry (covariances skipped)
struct RosOdometry {
  RosHeader header;
  std::string child_frame_id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

// geometry_msgs/TransformStamped, the element of tf2_msgs/TFMessage (and tf/tfMessage)
struct RosTransform {
  RosHeader header;
  std::string child_frame_id;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// sensor_msgs/Imu
struct RosImu {
  RosHeader header;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::array<double, 9> orientation_covariance{};  // [0] = -1: no orientation (REP 145)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();
};

// sensor_msgs/NavSatFix
struct RosNavSatFix {
  RosHeader header;
  int status = 0;  // NavSatStatus: -1 no fix, 0 fix, 1 SBAS fix, 2 GBAS fix
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;                      // above the WGS 84 ellipsoid
  std::array<double, 9> position_covariance{};  // m², east-north-up
  int position_covariance_type = 0;             // 0 unknown, 1 approximated, 2 diagonal, 3 known
};

class RosDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

RosLaserScan decode_laser_scan(std::string_view bytes);
RosOdometry decode_odometry(std::string_view bytes);
std::vector<RosTransform> decode_tf_message(std::string_view bytes);
RosImu decode_imu(std::string_view bytes);
RosNavSatFix decode_nav_sat_fix(std::string_view bytes);

// The message types laserslam decodes, with the MD5 sums of their definitions (a connection of
// the same type name with another sum has a different layout and is rejected).
// ROS 2 names ("sensor_msgs/msg/LaserScan") are the same kinds.
enum class RosMessageKind { kLaserScan, kOdometry, kTf, kImu, kNavSatFix, kOther };
RosMessageKind ros_message_kind(std::string_view type);
std::string_view ros_message_md5(RosMessageKind kind);

}  // namespace laserslam

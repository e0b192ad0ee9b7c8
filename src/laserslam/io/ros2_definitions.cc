#include "laserslam/io/ros2_definitions.h"

#include <map>
#include <set>
#include <vector>

#include "laserslam/io/ros_msg_schema.h"

namespace laserslam {
namespace {

struct Definition {
  const char* text;
  std::vector<const char*> uses;
};

// The fields of each type (constants and comments left out), from the ROS 2 common_interfaces
// and rcl_interfaces packages: first the time, header and geometry types the others are made of.
std::map<std::string, Definition> geometry_definitions() {
  return {
      {"builtin_interfaces/Time", {"int32 sec\nuint32 nanosec\n", {}}},
      {"std_msgs/Header",
       {"builtin_interfaces/Time stamp\nstring frame_id\n", {"builtin_interfaces/Time"}}},
      {"geometry_msgs/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Quaternion", {"float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n", {}}},
      {"geometry_msgs/Pose",
       {"geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
        {"geometry_msgs/Point", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/PoseStamped",
       {"std_msgs/Header header\ngeometry_msgs/Pose pose\n",
        {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"geometry_msgs/PoseWithCovariance",
       {"geometry_msgs/Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/Pose"}}},
      {"geometry_msgs/Twist",
       {"geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n",
        {"geometry_msgs/Vector3"}}},
      {"geometry_msgs/TwistWithCovariance",
       {"geometry_msgs/Twist twist\nfloat64[36] covariance\n", {"geometry_msgs/Twist"}}},
      {"geometry_msgs/Transform",
       {"geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
        {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/TransformStamped",
       {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
        {"std_msgs/Header", "geometry_msgs/Transform"}}},
      {"tf2_msgs/TFMessage",
       {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/TransformStamped"}}},
  };
}

// The sensor and navigation messages laserslam reads and writes, with the types above.
const std::map<std::string, Definition>& definitions() {
  static const std::map<std::string, Definition> kDefinitions = [] {
    std::map<std::string, Definition> all = geometry_definitions();
    all.merge(std::map<std::string, Definition>{
        {"sensor_msgs/LaserScan",
         {"std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n"
          "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n"
          "float32[] ranges\nfloat32[] intensities\n",
          {"std_msgs/Header"}}},
        {"sensor_msgs/Imu",
         {"std_msgs/Header header\ngeometry_msgs/Quaternion orientation\n"
          "float64[9] orientation_covariance\ngeometry_msgs/Vector3 angular_velocity\n"
          "float64[9] angular_velocity_covariance\ngeometry_msgs/Vector3 linear_acceleration\n"
          "float64[9] linear_acceleration_covariance\n",
          {"std_msgs/Header", "geometry_msgs/Quaternion", "geometry_msgs/Vector3"}}},
        {"sensor_msgs/NavSatStatus", {"int8 status\nuint16 service\n", {}}},
        {"sensor_msgs/NavSatFix",
         {"std_msgs/Header header\nsensor_msgs/NavSatStatus status\nfloat64 latitude\n"
          "float64 longitude\nfloat64 altitude\nfloat64[9] position_covariance\n"
          "uint8 position_covariance_type\n",
          {"std_msgs/Header", "sensor_msgs/NavSatStatus"}}},
        {"nav_msgs/Odometry",
         {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
          "geometry_msgs/TwistWithCovariance twist\n",
          {"std_msgs/Header", "geometry_msgs/PoseWithCovariance",
           "geometry_msgs/TwistWithCovariance"}}},
        {"nav_msgs/MapMetaData",
         {"builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\n"
          "uint32 height\ngeometry_msgs/Pose origin\n",
          {"builtin_interfaces/Time", "geometry_msgs/Pose"}}},
        {"nav_msgs/OccupancyGrid",
         {"std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n",
          {"std_msgs/Header", "nav_msgs/MapMetaData"}}},
        {"nav_msgs/Path",
         {"std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n",
          {"std_msgs/Header", "geometry_msgs/PoseStamped"}}},
    });
    return all;
  }();
  return kDefinitions;
}

// Every type `type` uses, depth first, each once.
void collect(const std::string& type, std::vector<std::string>& order,
             std::set<std::string>& seen) {
  for (const char* used : definitions().at(type).uses) {
    if (!seen.insert(used).second) continue;
    order.emplace_back(used);
    collect(used, order, seen);
  }
}

}  // namespace

std::string ros2_definition(std::string_view type_name) {
  const std::string type = normalized_type_name(type_name);
  const auto found = definitions().find(type);
  if (found == definitions().end()) return {};
  std::string text = found->second.text;
  std::vector<std::string> order;
  std::set<std::string> seen{type};
  collect(type, order, seen);
  for (const auto& used : order) {
    text += std::string(80, '=') + "\nMSG: " + used + "\n" + definitions().at(used).text;
  }
  return text;
}

}  // namespace laserslam

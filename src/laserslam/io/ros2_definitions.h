#pragma once

#include <string>
#include <string_view>

namespace laserslam {

// The ROS 2 (Humble and later) definitions of the messages laserslam reads and writes, in the
// "ros2msg" form a bag carries (the type's .msg text, then each type it uses after a line of '='
// and "MSG: package/Type"): sensor_msgs/msg/LaserScan, Imu, NavSatFix; nav_msgs/msg/Odometry,
// OccupancyGrid, Path; tf2_msgs/msg/TFMessage. Used for the MCAP files laserslam writes, and for
// .db3 bags older than Iron, which carry no definitions. Empty for another type.
std::string ros2_definition(std::string_view type_name);

}  // namespace laserslam

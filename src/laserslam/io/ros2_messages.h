#pragma once

#include <vector>

#include "laserslam/io/cdr_message.h"
#include "laserslam/io/ros_messages.h"

namespace laserslam {

// The ROS 2 messages laserslam reads, from their decoded CDR (decode_cdr) into the same structs
// as the ROS 1 decoders give. The fields are looked up by name in the bag's own definition, so a
// definition that lacks one throws CdrError naming it. ROS 2 headers have no seq (0 here); their
// stamp is builtin_interfaces/Time (sec, nanosec).
RosLaserScan laser_scan_from(const MsgValue& message);
RosOdometry odometry_from(const MsgValue& message);
std::vector<RosTransform> tf_message_from(const MsgValue& message);
RosImu imu_from(const MsgValue& message);
RosNavSatFix nav_sat_fix_from(const MsgValue& message);

}  // namespace laserslam

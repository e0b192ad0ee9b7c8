#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Encodes the ROS 2 messages laserslam writes as CDR (CdrWriter), laid out by the definitions of
// ros2_definition(): what `convert` and the run.mcap outputs hold. Stamps are seconds, written
// as builtin_interfaces/Time (sec, nanosec).

struct FrameTransform {
  double stamp_s = 0.0;
  std::string parent;
  std::string child;
  Eigen::Isometry3d parent_from_child = Eigen::Isometry3d::Identity();
};

// A grid as nav_msgs/OccupancyGrid: row-major from the origin cell, -1 unknown, 0..100 occupied
// probability in percent.
struct OccupancyGridMessage {
  double stamp_s = 0.0;
  std::string frame_id = "map";
  float resolution_m = 0.05F;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  Pose2 origin;  // of the cell (0, 0)'s corner
  std::vector<std::int8_t> data;
};

std::string encode_laser_scan(const LaserScan& scan, const std::string& frame_id);
std::string encode_odometry(const Odometry& odometry, const std::string& frame_id,
                            const std::string& child_frame_id);
std::string encode_tf_message(const std::vector<FrameTransform>& transforms);
std::string encode_imu(const ImuSample& imu, const std::string& frame_id);
std::string encode_nav_sat_fix(const GpsFix& fix, const std::string& frame_id);
std::string encode_occupancy_grid(const OccupancyGridMessage& grid);
// Planar poses as geometry_msgs/Pose: z = 0, rotation about z.
std::string encode_path(double stamp_s, const std::string& frame_id, const Trajectory& poses);

// A planar pose as a 3D transform (z = 0, rotation about z), e.g. for FrameTransform.
Eigen::Isometry3d isometry_of(const Pose2& pose);

// Seconds as ns (rounded), and as builtin_interfaces/Time.
std::uint64_t stamp_ns(double stamp_s);

}  // namespace laserslam

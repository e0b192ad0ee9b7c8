#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/occupancy_grid.h"

namespace laserslam {

// What `laserslam slam` saves so that a later run can continue the same map (--resume): the
// best particle's map (lossless log-odds), its pose and odometry at the last scan, and the
// trajectory so far. The filter restarts from it with all particles at that pose.
struct SlamState {
  static constexpr int kVersion = 1;
  Pose2 pose;
  std::optional<Pose2> odometry;
  std::string motion_source;  // "odometry" or "none"
  std::string laser_sensor;   // the scans the map was built from (FLASER, a ROS topic, ...)
  std::size_t scans = 0;
  std::size_t updates = 0;
  Trajectory trajectory;
  OccupancyGrid grid;
  std::string file;  // where it was read from (for messages); empty when not read
};

// File format (state.lss): a text header of "key value" lines ending with "end", then the
// map's non-empty 64×64 tiles as binary records (int32 tile x, int32 tile y, 4096 uint16 cell
// values, little-endian) and the trajectory (float64 t, x, y, theta per scan). Written
// atomically.
void write_slam_state(const std::filesystem::path& path, const SlamState& state);
// Throws InputError naming the file and the field when the file is missing, not a state file,
// of another version, or cut short.
SlamState read_slam_state(const std::filesystem::path& path);

}  // namespace laserslam

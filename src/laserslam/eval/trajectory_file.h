#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/io/log_source.h"

namespace laserslam {

// Which pose of a log's scans makes the trajectory.
enum class LogPose {
  kLogged,    // the scan's logged pose (CARMEN FLASER x y theta: corrected in a corrected log)
  kOdometry,  // the scan's odometry pose (FLASER odom_x odom_y odom_theta)
};

inline constexpr std::array<std::pair<LogPose, std::string_view>, 2> enum_names(
    LogPose /*unused*/) {
  return {{{LogPose::kLogged, "logged"}, {LogPose::kOdometry, "odometry"}}};
}

struct TrajectoryFileOptions {
  LogPose log_pose = LogPose::kLogged;
  // Scans of which sensor give the poses (FLASER, ROBOTLASER1, a bag topic); empty: the sensor
  // of the log's first scan.
  std::string scan_sensor;
  LogSourceOptions log;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("log_pose", log_pose);
    v("scan_sensor", scan_sensor);
    v("log", log);
  }
  void validate() const;
};

struct TrajectoryFile {
  std::string path;
  std::string format;  // "tum" or "log"
  Trajectory poses;    // in file order
};

// Reads a trajectory from a TUM file (first data field a number) or from a laser log (anything
// open_log reads: CARMEN, a corrected CARMEN log such as `laserslam slam` writes, a ROS bag),
// one pose per scan. Chosen by content. Throws InputError naming the file when it holds no pose.
TrajectoryFile read_trajectory_file(const std::filesystem::path& path,
                                    const TrajectoryFileOptions& options = {});

}  // namespace laserslam

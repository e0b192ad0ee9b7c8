#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// One sweep of a 2D laser range finder, in the laser frame. Beam i points at angle(i):
// angle_min_rad + i * angle_increment_rad, or beam_angles_rad[i] for irregular scans. A reading
// that is 0, NaN, inf, below range_min_m or at/beyond range_max_m is a *no-return*: it stays in the
// scan (it is evidence of free space up to a limit) but is never a hit.
struct LaserScan {
  double timestamp_s = 0.0;
  std::string sensor = "FLASER";  // source name: FLASER, RLASER, ROBOTLASER1, a ROS topic, ...
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges_m;
  std::vector<float> intensities;  // empty when the sensor gives none
  // When not empty, the angle of each beam, overriding angle_min/increment: scans that are no
  // longer evenly spaced, e.g. after projection of a tilted scan onto the horizontal plane.
  std::vector<double> beam_angles_rad;

  // Pose of the laser in the map frame as logged (CARMEN FLASER x y theta). Corrected logs carry
  // the corrected pose here; raw logs carry odometry.
  std::optional<Pose2> laser_pose;
  // Odometry pose of the robot base at scan time (CARMEN FLASER odom_x odom_y odom_theta).
  std::optional<Pose2> odometry_pose;
  // Mounting of the laser on the base (base -> laser).
  Pose2 laser_offset;

  std::size_t size() const { return ranges_m.size(); }
  double angle(std::size_t beam) const {
    return beam_angles_rad.empty() ? angle_min_rad + static_cast<double>(beam) * angle_increment_rad
                                   : beam_angles_rad[beam];
  }
  double angle_max_rad() const;
  bool is_hit(std::size_t beam) const;
  // End point of beam `beam` in the laser frame (only meaningful for hits).
  Eigen::Vector2d point(std::size_t beam) const;
  std::size_t hit_count() const;
};

bool is_hit_range(float range_m, double range_min_m, double range_max_m);

}  // namespace laserslam

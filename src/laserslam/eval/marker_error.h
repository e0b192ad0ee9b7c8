#pragma once

#include <optional>
#include <string>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/io/marker_file.h"

namespace laserslam {

struct MarkerErrorEntry {
  std::string id;
  double timestamp_s = 0.0;
  Eigen::Vector2d surveyed_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimated_m = Eigen::Vector2d::Zero();
  double error_m = 0.0;
  double cumulative_error_m = 0.0;  // sum of the errors up to and including this marker
};

struct MarkerErrorReport {
  std::vector<MarkerErrorEntry> markers;  // in time order
  double max_error_m = 0.0;
  double mean_error_m = 0.0;
  double final_error_m = 0.0;  // at the last marker
  double cumulative_error_m = 0.0;
};

// The helmet experiments' measure: distance between the estimated position at each marker's
// time stamp and its surveyed position. `start_pose` places the estimate in the survey frame
// (the estimate starts at the identity; the surveyed start pose is known). Throws InputError
// naming `markers_name` when a marker's time lies outside the trajectory.
MarkerErrorReport evaluate_markers(const Trajectory& estimate,
                                   const std::vector<ReferenceMarker>& markers,
                                   const Pose2& start_pose, const std::string& markers_name);

}  // namespace laserslam

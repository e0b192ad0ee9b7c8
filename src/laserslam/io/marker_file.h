#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace laserslam {

// A surveyed reference marker on the floor and the time the walker passed it (helmet
// experiments). File format, one pass per line, '#' starts a comment:
//   id x_m y_m timestamp_s   a surveyed marker and a time the walker passed it
//   id timestamp_s           another pass of a marker surveyed on an earlier line
// A marker surveyed twice must be at the same position.
struct ReferenceMarker {
  std::string id;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double timestamp_s = 0.0;
};

void write_markers(const std::filesystem::path& path, const std::vector<ReferenceMarker>& markers);
// Throws InputError naming file, line and field (also for a pass naming an id that no earlier
// line surveyed, and for an id surveyed at two positions).
std::vector<ReferenceMarker> read_markers(const std::filesystem::path& path);

}  // namespace laserslam

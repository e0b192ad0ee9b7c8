#pragma once

// A mapping command's run.mcap read back with laserslam's own MCAP reader and CDR decoder (the
// bag's own ros2msg schemas), and checked against the map.pgm/.yaml and trajectory.tum the
// command wrote beside it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "laserslam/geometry/trajectory.h"

namespace laserslam::testing {

// nav_msgs/msg/OccupancyGrid as decoded.
struct DecodedGrid {
  double stamp_s = 0.0;
  double resolution_m = 0.0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<int> data;  // row-major from the lower-left cell, -1 unknown, else 0..100
  std::size_t known_cells() const;
};

struct DecodedRun {
  std::map<std::string, std::size_t> messages;  // by topic
  std::vector<DecodedGrid> maps;                // /map, in log-time order
  Trajectory path;                              // the last /trajectory's poses
  double path_stamp_s = 0.0;
  Trajectory map_to_base;  // /tf map → base_link, one pose per message
};

// Every message of every topic is decoded (a message that does not decode fails the test).
DecodedRun read_run_mcap(const std::filesystem::path& path);

// The grid shows what the map_server files show: the raster of `directory`/`basename`.yaml
// (size, resolution, origin) and, cell by cell, the trinary image's classes (0 occupied: at
// least 65 %, 254 free: at most 45 %, 205: unknown or in between; configs' default thresholds).
void expect_grid_matches_map_files(const DecodedGrid& grid, const std::filesystem::path& directory,
                                   const std::string& basename = "map");

// /trajectory holds trajectory.tum's poses (stamps to the ns, positions and headings to float
// precision), and tf map → base_link at every scan the trajectory has a pose for is that pose.
void expect_path_matches_tum(const DecodedRun& run, const std::filesystem::path& tum);

}  // namespace laserslam::testing

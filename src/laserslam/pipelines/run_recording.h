#pragma once

#include <filesystem>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/io/ros2_message_writer.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// The grid as nav_msgs/OccupancyGrid over the raster map.pgm shows (raster_for: the observed
// cells plus the margin, same width, height and origin): unknown cells -1, known ones their
// occupancy probability in percent (0..100).
OccupancyGridMessage occupancy_grid_message(const OccupancyGrid& grid,
                                            const MapExportOptions& options, double stamp_s);

// Which pose a mapping command's trajectory gives: the robot base's (slam) or the laser's (map).
enum class TrajectoryFrame { kBase, kLaser };

// run.mcap beside a mapping command's PNGs, so that the run opens in Foxglove as it is: the log
// re-read from `log` (its scans on /scan, odometry, ...: Ros2LogWriter), tf map → base_link at
// each scan from the trajectory, the trajectory as nav_msgs/msg/Path on /trajectory, and the
// final map on /map. Written atomically.
void write_run_mcap(const std::filesystem::path& path, MeasurementSource& log,
                    const Trajectory& trajectory, TrajectoryFrame frame, const OccupancyGrid& grid,
                    const MapExportOptions& options);

}  // namespace laserslam

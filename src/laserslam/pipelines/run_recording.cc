#include "laserslam/pipelines/run_recording.h"

#include <algorithm>
#include <cmath>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/ros2_log_writer.h"

namespace laserslam {

OccupancyGridMessage occupancy_grid_message(const OccupancyGrid& grid,
                                            const MapExportOptions& options, double stamp_s) {
  const MapRaster raster = raster_for(grid, options);
  OccupancyGridMessage message;
  message.stamp_s = stamp_s;
  message.resolution_m = static_cast<float>(raster.resolution_m);
  message.width = static_cast<std::uint32_t>(raster.width);
  message.height = static_cast<std::uint32_t>(raster.height);
  const Eigen::Vector2d origin = raster.origin_m();
  message.origin = Pose2(origin.x(), origin.y(), 0.0);
  message.data.reserve(static_cast<std::size_t>(raster.width) * raster.height);
  // Row-major from the lower-left cell (nav_msgs/OccupancyGrid), i.e. image rows bottom-up.
  for (int y = raster.height - 1; y >= 0; --y) {
    for (int x = 0; x < raster.width; ++x) {
      const Cell cell = raster.cell_at_pixel(x, y);
      message.data.push_back(grid.is_known(cell) ? static_cast<std::int8_t>(
                                                       std::lround(100.0 * grid.probability(cell)))
                                                 : std::int8_t{-1});
    }
  }
  return message;
}

void write_run_mcap(const std::filesystem::path& path, MeasurementSource& log,
                    const Trajectory& trajectory, TrajectoryFrame frame, const OccupancyGrid& grid,
                    const MapExportOptions& options) {
  AtomicFile file(path);
  mcap::Writer writer(file.stream());
  Ros2LogWriter out(writer);
  double last_stamp_s = trajectory.empty() ? 0.0 : trajectory.back().timestamp_s;
  while (auto measurement = log.next()) {
    if (const auto* scan = std::get_if<LaserScan>(&*measurement)) {
      if (const auto pose = pose_at(trajectory, scan->timestamp_s)) {
        const Pose2 base =
            frame == TrajectoryFrame::kBase ? *pose : *pose * scan->laser_offset.inverse();
        out.write_transforms({{scan->timestamp_s, "map", "base_link", isometry_of(base)}});
      }
    }
    last_stamp_s = std::max(last_stamp_s, timestamp_of(*measurement));
    out.write(*measurement);
  }
  out.write_path(last_stamp_s, trajectory);
  out.write_map(occupancy_grid_message(grid, options, last_stamp_s));
  writer.finish();
  file.commit();
}

}  // namespace laserslam

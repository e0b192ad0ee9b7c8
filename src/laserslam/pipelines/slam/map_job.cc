#include "laserslam/pipelines/slam/map_job.h"

#include <chrono>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/tum_file.h"

namespace laserslam {

void MapJobOptions::validate() const {
  validate_nested(mapper, "mapper");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
}

MapJobResult run_map_job(MeasurementSource& source, const MapJobOptions& options,
                         const ProgressCallback& progress) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  MapJobResult result{KnownPoseMapper(options.mapper), {}};
  while (auto measurement = source.next()) {
    const auto* scan = std::get_if<LaserScan>(&*measurement);
    if (scan == nullptr) continue;
    if (!scan->laser_pose) {
      throw InputError(source.name(), 0, scan->sensor,
                       "scan at t=" + std::to_string(scan->timestamp_s) + " has no logged pose");
    }
    result.mapper.insert(*scan, *scan->laser_pose);
    if (progress && result.mapper.scans_inserted() % 16 == 0) {
      progress({result.mapper.scans_inserted(), 0, source.fraction_consumed()});
    }
  }
  if (result.mapper.scans_inserted() == 0) {
    throw InputError(source.name(), 0, "", "log holds no laser scans");
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Metrics& metrics = result.metrics;
  metrics.set("scans", result.mapper.scans_inserted());
  metrics.set("beams", result.mapper.beams_inserted());
  metrics.set("cells_updated", result.mapper.cells_updated());
  metrics.set("wall_time_s", wall_s);
  metrics.set("trajectory_length_m", path_length_m(result.mapper.trajectory()));
  metrics.set("resolution_m", result.mapper.grid().resolution_m());
  std::size_t occupied = 0;
  std::size_t free = 0;
  if (const auto bounds = result.mapper.grid().known_bounds()) {
    for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
      for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
        const CellState state = cell_state(result.mapper.grid(), {x, y}, options.map_export);
        occupied += state == CellState::kOccupied ? 1 : 0;
        free += state == CellState::kFree ? 1 : 0;
      }
    }
  }
  metrics.set("occupied_cells", occupied);
  metrics.set("free_cells", free);
  return result;
}

void write_map_job_outputs(const std::filesystem::path& directory, const MapJobResult& result,
                           const MapJobOptions& options) {
  write_map(directory, result.mapper.grid(), {{&result.mapper.trajectory(), {220, 30, 30}, 1}},
            options.map_export);
  write_tum(directory / "trajectory.tum", result.mapper.trajectory());
  result.metrics.write(directory);
}

}  // namespace laserslam

#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "laserslam/common/progress.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

struct LocalizeJobOptions {
  // The particle filter, localizing in a fixed map (its grid resolution is the map's).
  RbpfOptions localization;
  // Spread of the particles around the initial pose.
  double initial_sigma_xy_m = 0.1;
  double initial_sigma_theta_rad = 0.05;
  std::string laser_sensor;  // empty: the first laser seen
  MapExportOptions map_export;
  RunRecordingOptions run_mcap;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("localization", localization);
    v("initial_sigma_xy_m", initial_sigma_xy_m);
    v("initial_sigma_theta_rad", initial_sigma_theta_rad);
    v("laser_sensor", laser_sensor);
    v("map_export", map_export);
    v("run_mcap", run_mcap);
  }
  void validate() const;
};

struct LocalizeJobResult {
  Trajectory trajectory;  // one pose per scan
  Trajectory odometry;
  RbpfStatistics statistics;
  Metrics metrics;
};

// Monte Carlo localization in `map` from `initial_pose` (absent: the first scan's odometry,
// i.e. a map made by `laserslam slam` from the same log). The map is never written: memory
// stays that of the map plus the particles. Throws InputError as run_slam_job does.
LocalizeJobResult run_localize_job(MeasurementSource& source, const OccupancyGrid& map,
                                   const LocalizeJobOptions& options,
                                   const std::optional<Pose2>& initial_pose = std::nullopt,
                                   const ProgressCallback& progress = {});

// trajectory.tum, localization.pgm/yaml/png (the map with the trajectory drawn), metrics.json.
void write_localize_job_outputs(const std::filesystem::path& directory,
                                const LocalizeJobResult& result, const OccupancyGrid& map,
                                const LocalizeJobOptions& options);

}  // namespace laserslam

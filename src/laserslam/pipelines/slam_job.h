#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "laserslam/common/progress.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/slam_state.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

struct SlamJobOptions {
  RbpfOptions slam;
  MapExportOptions map_export;
  // The laser the map is built from (FLASER, RLASER, a ROS topic); empty: the first one seen.
  std::string laser_sensor;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("slam", slam);
    v("map_export", map_export);
    v("laser_sensor", laser_sensor);
  }
  void validate() const;
};

struct SlamJobResult {
  Trajectory trajectory;  // best particle, one pose per scan (a resumed run's earlier scans first)
  Trajectory odometry;    // the odometry of this run's scans, as read
  SlamState state;        // what --resume continues from (map, pose, trajectory)
  RbpfStatistics statistics;
  Metrics metrics;
};

// source → (identity preprocessing) → odometry (scan's own, else the latest ODOM message) or
// none → Rbpf. `resume`: continue from a saved state. Throws InputError when the log holds no
// scan of the laser, has no odometry in odometry mode, or the state does not fit the options.
SlamJobResult run_slam_job(MeasurementSource& source, const SlamJobOptions& options,
                           const std::optional<SlamState>& resume = std::nullopt,
                           const ProgressCallback& progress = {});

// map.pgm/yaml/png, trajectory.tum, neff.csv, state.lss, metrics.json and, when `log_again`
// re-reads the input log, corrected.log (CARMEN, scans at their corrected poses).
void write_slam_job_outputs(const std::filesystem::path& directory, const SlamJobResult& result,
                            const SlamJobOptions& options, MeasurementSource* log_again = nullptr);

}  // namespace laserslam

#include "laserslam/pipelines/slam/localize_job.h"

#include <algorithm>
#include <chrono>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/slam/slam_job_report.h"
#include "laserslam/report/report_html.h"
#include "laserslam/slam/scan_stream.h"

namespace laserslam {

void LocalizeJobOptions::validate() const {
  validate_nested(localization, "localization");
  require_non_negative(initial_sigma_xy_m, "initial_sigma_xy_m");
  require_non_negative(initial_sigma_theta_rad, "initial_sigma_theta_rad");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
}

LocalizeJobResult run_localize_job(MeasurementSource& source, const OccupancyGrid& map,
                                   const LocalizeJobOptions& options,
                                   const std::optional<Pose2>& initial_pose,
                                   const ProgressCallback& progress) {
  options.validate();
  if (!map.known_bounds()) throw InputError(source.name(), 0, "map", "the map is empty");
  const auto start_time = std::chrono::steady_clock::now();
  RbpfOptions filter_options = options.localization;
  filter_options.grid.resolution_m = map.resolution_m();
  RbpfStart start;
  start.pose = initial_pose;
  start.grid = map;
  start.fixed_map = true;
  start.initial_sigma = {options.initial_sigma_xy_m, options.initial_sigma_xy_m,
                         options.initial_sigma_theta_rad};
  const bool with_odometry = filter_options.motion_source == MotionSource::kOdometry;
  Rbpf filter(filter_options, std::move(start));
  LocalizeJobResult result;
  ScanStream stream(source, options.laser_sensor, with_odometry);
  while (auto item = stream.next()) {
    filter.add_scan(*item->scan, item->odometry);
    if (item->odometry) result.odometry.push_back({item->scan->timestamp_s, *item->odometry});
    if (progress && filter.statistics().scans % 16 == 0) {
      progress({filter.statistics().scans, 0, source.fraction_consumed()});
    }
  }
  if (filter.statistics().scans == 0) {
    if (stream.scans_without_odometry() > 0) {
      throw InputError(source.name(), 0, "odometry",
                       "log has laser scans but no odometry; run without odometry with --set "
                       "localization.motion_source=none");
    }
    throw InputError(source.name(), 0, "", "log holds no laser scans");
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  result.trajectory = filter.trajectory();
  result.statistics = filter.statistics();
  const RbpfStatistics& statistics = result.statistics;
  Metrics& metrics = result.metrics;
  metrics.set("scans", statistics.scans);
  metrics.set("updates", statistics.updates);
  metrics.set("resamplings", statistics.resamplings);
  metrics.set("particles", filter_options.particles);
  metrics.set("fallback_proposals", statistics.fallback_proposals);
  metrics.set("tracked_scans", statistics.tracked_scans);
  metrics.set("tracked_fraction", static_cast<double>(statistics.tracked_scans) /
                                      static_cast<double>(statistics.scans));
  double neff_min = 1e300;
  for (const NeffSample& sample : statistics.neff) neff_min = std::min(neff_min, sample.neff);
  metrics.set("neff_min", statistics.neff.empty() ? 0.0 : neff_min);
  metrics.set("wall_time_s", wall_s);
  metrics.set("scans_per_second", static_cast<double>(statistics.scans) / std::max(wall_s, 1e-9));
  metrics.set("trajectory_length_m", path_length_m(result.trajectory));
  metrics.set("laser_sensor", stream.laser());
  return result;
}

void write_localize_job_outputs(const std::filesystem::path& directory,
                                const LocalizeJobResult& result, const OccupancyGrid& map,
                                const LocalizeJobOptions& options) {
  write_tum(directory / "trajectory.tum", result.trajectory);
  write_map(directory, map, {{&result.trajectory, {220, 30, 30}, 1}}, options.map_export,
            "localization");
  write_report_html(directory, localize_run_report(result, map, options));
  result.metrics.write(directory);
}

}  // namespace laserslam

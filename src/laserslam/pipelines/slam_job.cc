#include "laserslam/pipelines/slam_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/tum_file.h"

namespace laserslam {
namespace {

const char* motion_source_name(MotionSource source) {
  return source == MotionSource::kOdometry ? "odometry" : "none";
}

}  // namespace

void SlamJobOptions::validate() const {
  validate_nested(slam, "slam");
  validate_nested(map_export, "map_export");
}

SlamJobResult run_slam_job(MeasurementSource& source, const SlamJobOptions& options,
                           const std::optional<SlamState>& resume,
                           const ProgressCallback& progress) {
  options.validate();
  const auto start_time = std::chrono::steady_clock::now();
  const bool with_odometry = options.slam.motion_source == MotionSource::kOdometry;
  std::string laser = options.laser_sensor;
  RbpfStart start;
  if (resume) {
    if (resume->grid.resolution_m() != options.slam.grid.resolution_m) {
      char message[160];
      std::snprintf(message, sizeof(message),
                    "saved map has %g m cells, the options ask for %g m (slam.grid.resolution_m)",
                    resume->grid.resolution_m(), options.slam.grid.resolution_m);
      throw InputError(resume->file.empty() ? "resumed state" : resume->file, 0, "resolution_m",
                       message);
    }
    if (laser.empty()) laser = resume->laser_sensor;
    start.pose = resume->pose;
    start.grid = resume->grid;
    start.odometry = resume->odometry;
  }
  Rbpf filter(options.slam, std::move(start));
  SlamJobResult result;
  std::optional<Pose2> latest_odometry;
  std::size_t scans_without_odometry = 0;
  std::size_t other_laser_scans = 0;
  while (auto measurement = source.next()) {
    if (const auto* odometry = std::get_if<Odometry>(&*measurement)) {
      latest_odometry = odometry->pose;
      continue;
    }
    const auto* scan = std::get_if<LaserScan>(&*measurement);
    if (scan == nullptr) continue;
    if (laser.empty()) laser = scan->sensor;
    if (scan->sensor != laser) {
      ++other_laser_scans;
      continue;
    }
    const std::optional<Pose2> odometry =
        scan->odometry_pose ? scan->odometry_pose : latest_odometry;
    if (with_odometry && !odometry) {
      // Odometry may start a little after the laser; scans before it cannot be placed.
      ++scans_without_odometry;
      continue;
    }
    filter.add_scan(*scan, odometry);
    if (odometry) result.odometry.push_back({scan->timestamp_s, *odometry});
    if (progress && filter.statistics().scans % 16 == 0) {
      progress({filter.statistics().scans, 0, source.fraction_consumed()});
    }
  }
  if (filter.statistics().scans == 0) {
    if (scans_without_odometry > 0) {
      throw InputError(source.name(), 0, "odometry",
                       "log has laser scans but no odometry; run without odometry with --set "
                       "slam.motion_source=none");
    }
    if (resume && other_laser_scans > 0) {
      throw InputError(
          source.name(), 0, laser,
          "log holds no scans of laser '" + laser + "', which the resumed map was built from");
    }
    throw InputError(source.name(), 0, "", "log holds no laser scans");
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  const RbpfStatistics& statistics = filter.statistics();
  result.statistics = statistics;
  const Trajectory run = filter.trajectory();
  if (resume) result.trajectory = resume->trajectory;
  result.trajectory.insert(result.trajectory.end(), run.begin(), run.end());
  SlamState& state = result.state;
  state.grid = filter.best().grid;
  state.pose = run.back().pose;
  state.odometry = filter.last_odometry();
  if (!with_odometry) state.odometry.reset();
  state.motion_source = motion_source_name(options.slam.motion_source);
  state.laser_sensor = laser;
  state.scans = (resume ? resume->scans : 0) + statistics.scans;
  state.updates = (resume ? resume->updates : 0) + statistics.updates;
  state.trajectory = result.trajectory;

  Metrics& metrics = result.metrics;
  metrics.set("scans", statistics.scans);
  metrics.set("updates", statistics.updates);
  metrics.set("resamplings", statistics.resamplings);
  metrics.set("particles", options.slam.particles);
  metrics.set("proposals", statistics.proposals);
  metrics.set("fallback_proposals", statistics.fallback_proposals);
  metrics.set("degenerate_matches", statistics.degenerate_matches);
  metrics.set("tracked_scans", statistics.tracked_scans);
  metrics.set("scans_without_odometry", scans_without_odometry);
  metrics.set("other_laser_scans", other_laser_scans);
  metrics.set("resumed", resume.has_value());
  metrics.set("motion_source", motion_source_name(options.slam.motion_source));
  metrics.set("laser_sensor", laser);
  double neff_min = 1e300;
  double neff_sum = 0.0;
  for (const NeffSample& sample : statistics.neff) {
    neff_min = std::min(neff_min, sample.neff);
    neff_sum += sample.neff;
  }
  metrics.set("neff_min", neff_min);
  metrics.set("neff_mean", neff_sum / static_cast<double>(statistics.neff.size()));
  metrics.set("neff_final", statistics.neff.back().neff);
  metrics.set("wall_time_s", wall_s);
  metrics.set("scans_per_second", static_cast<double>(statistics.scans) / std::max(wall_s, 1e-9));
  metrics.set("trajectory_length_m", path_length_m(run));
  metrics.set("odometry_length_m", path_length_m(result.odometry));
  metrics.set("resolution_m", options.slam.grid.resolution_m);
  metrics.set("map_tiles", state.grid.allocated_tile_count());
  return result;
}

void write_slam_job_outputs(const std::filesystem::path& directory, const SlamJobResult& result,
                            const SlamJobOptions& options, MeasurementSource* log_again) {
  write_map(directory, result.state.grid,
            {{&result.odometry, {60, 120, 220}, 1}, {&result.trajectory, {220, 30, 30}, 1}},
            options.map_export);
  write_tum(directory / "trajectory.tum", result.trajectory);
  {
    AtomicFile neff(directory / "neff.csv");
    neff.stream() << "scan,timestamp_s,neff,resampled\n";
    char line[128];
    for (const NeffSample& sample : result.statistics.neff) {
      std::snprintf(line, sizeof(line), "%zu,%.6f,%.4f,%d\n", sample.scan, sample.timestamp_s,
                    sample.neff, sample.resampled ? 1 : 0);
      neff.stream() << line;
    }
    neff.commit();
  }
  write_slam_state(directory / "state.lss", result.state);
  if (log_again != nullptr) {
    // This run's scans follow the earlier runs' in the trajectory.
    const std::size_t first = result.trajectory.size() - result.statistics.scans;
    std::size_t index = first;
    CarmenWriter writer(directory / "corrected.log");
    writer.write_comment("laserslam slam: scans of laser " + result.state.laser_sensor +
                         " at their corrected poses; odometry as logged");
    const bool with_odometry = options.slam.motion_source == MotionSource::kOdometry;
    std::optional<Pose2> latest_odometry;
    while (auto measurement = log_again->next()) {
      if (const auto* odometry = std::get_if<Odometry>(&*measurement))
        latest_odometry = odometry->pose;
      if (auto* scan = std::get_if<LaserScan>(&*measurement);
          scan != nullptr && scan->sensor == result.state.laser_sensor &&
          (!with_odometry || scan->odometry_pose || latest_odometry) &&
          index < result.trajectory.size()) {
        scan->laser_pose = result.trajectory[index++].pose * scan->laser_offset;
      }
      writer.write(*measurement);
    }
    writer.commit();
  }
  result.metrics.write(directory);
}

}  // namespace laserslam

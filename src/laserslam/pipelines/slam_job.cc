#include "laserslam/pipelines/slam_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/job_reports.h"
#include "laserslam/pipelines/live_frames.h"
#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

const char* motion_source_name(MotionSource source) {
  return source == MotionSource::kOdometry ? "odometry" : "none";
}

}  // namespace

void SlamJobOptions::validate() const {
  validate_nested(slam, "slam");
  validate_nested(refinement, "refinement");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
}

SlamJobResult run_slam_job(const SourceOpener& open, const SlamJobOptions& options,
                           const std::optional<SlamState>& resume, const ProgressCallback& progress,
                           LiveFeed* live) {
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
  const auto source = open();
  ScanStream stream(*source, laser, with_odometry);
  RbpfLivePublisher live_publisher;
  while (auto item = stream.next()) {
    filter.add_scan(*item->scan, item->odometry);
    if (live != nullptr)
      live_publisher.publish(*live, filter, item->scan->timestamp_s, options.map_export);
    result.filter_trajectory.push_back({item->scan->timestamp_s, Pose2()});
    if (item->odometry) result.odometry.push_back({item->scan->timestamp_s, *item->odometry});
    if (progress && filter.statistics().scans % 16 == 0) {
      progress({filter.statistics().scans, 0, source->fraction_consumed()});
    }
  }
  laser = stream.laser();
  if (filter.statistics().scans == 0) {
    if (stream.scans_without_odometry() > 0) {
      throw InputError(source->name(), 0, "odometry",
                       "log has laser scans but no odometry; run without odometry with --set "
                       "slam.motion_source=none");
    }
    if (resume && stream.other_laser_scans() > 0) {
      throw InputError(
          source->name(), 0, laser,
          "log holds no scans of laser '" + laser + "', which the resumed map was built from");
    }
    throw InputError(source->name(), 0, "", "log holds no laser scans");
  }
  const double filter_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  const RbpfStatistics& statistics = filter.statistics();
  result.statistics = statistics;
  result.filter_trajectory = filter.trajectory();
  if (!with_odometry) result.odometry.clear();

  Trajectory run = result.filter_trajectory;
  OccupancyGrid grid = filter.best().grid;
  RefinementResult refinement;
  if (options.refinement.enabled) {
    RefinementInput input;
    input.trajectory = result.filter_trajectory;
    input.odometry = result.odometry;
    for (const NeffSample& update : statistics.neff) input.map_scans.push_back(update.scan);
    input.laser = laser;
    input.with_odometry = with_odometry;
    refinement =
        refine_trajectory(open, input, filter.best().field, options.slam, options.refinement);
    if (refinement.passes > 0) {
      run = refinement.trajectory;
      grid = std::move(refinement.grid);
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  if (resume) result.trajectory = resume->trajectory;
  result.trajectory.insert(result.trajectory.end(), run.begin(), run.end());
  SlamState& state = result.state;
  state.grid = std::move(grid);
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
  metrics.set("scans_without_odometry", stream.scans_without_odometry());
  metrics.set("other_laser_scans", stream.other_laser_scans());
  metrics.set("resumed", resume.has_value());
  metrics.set("motion_source", motion_source_name(options.slam.motion_source));
  metrics.set("laser_sensor", laser);
  metrics.set("refinement_passes", refinement.passes);
  metrics.set("refinement_constraints", refinement.constraints);
  metrics.set("refinement_chi2_before", refinement.chi_squared_before);
  metrics.set("refinement_chi2_after", refinement.chi_squared_after);
  double neff_min = 1e300;
  double neff_sum = 0.0;
  for (const NeffSample& sample : statistics.neff) {
    neff_min = std::min(neff_min, sample.neff);
    neff_sum += sample.neff;
  }
  metrics.set("neff_min", neff_min);
  metrics.set("neff_mean", neff_sum / static_cast<double>(statistics.neff.size()));
  metrics.set("neff_final", statistics.neff.back().neff);
  metrics.set("filter_time_s", filter_s);
  metrics.set("wall_time_s", wall_s);
  metrics.set("scans_per_second", static_cast<double>(statistics.scans) / std::max(wall_s, 1e-9));
  metrics.set("trajectory_length_m", path_length_m(run));
  metrics.set("odometry_length_m", path_length_m(result.odometry));
  metrics.set("resolution_m", options.slam.grid.resolution_m);
  metrics.set("map_tiles", state.grid.allocated_tile_count());
  return result;
}

void write_slam_job_outputs(const std::filesystem::path& directory, const SlamJobResult& result,
                            const SlamJobOptions& options, const SourceOpener& open) {
  write_map(directory, result.state.grid,
            {{&result.odometry, {60, 120, 220}, 1}, {&result.trajectory, {220, 30, 30}, 1}},
            options.map_export);
  write_tum(directory / "trajectory.tum", result.trajectory);
  write_tum(directory / "filter_trajectory.tum", result.filter_trajectory);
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
  if (open) {
    // The log as it is, with this run's scans at their corrected poses (earlier runs' first).
    const auto source = open();
    const bool with_odometry = options.slam.motion_source == MotionSource::kOdometry;
    std::size_t index = result.trajectory.size() - result.statistics.scans;
    CarmenWriter writer(directory / "corrected.log");
    writer.write_comment("laserslam slam: scans of laser " + result.state.laser_sensor +
                         " at their corrected poses; odometry as logged");
    std::optional<Pose2> latest_odometry;
    while (auto measurement = source->next()) {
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
  write_report_html(directory, slam_run_report(result, options));
  result.metrics.write(directory);
}

}  // namespace laserslam

#include "laserslam/pipelines/slam/slam_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

#include "laserslam/common/error.h"
#include "laserslam/common/stopwatch.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/slam/slam_job_report.h"
#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

const char* motion_source_name(MotionSource source) {
  return source == MotionSource::kOdometry ? "odometry" : "none";
}

}  // namespace

void SlamJobOptions::validate() const {
  validate_nested(slam, "slam");
  validate_nested(local_slam, "local_slam");
  validate_nested(back_end, "back_end");
  validate_nested(refinement, "refinement");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
}

namespace {

RbpfStart resume_start(const SlamJobOptions& options, const std::optional<SlamState>& resume) {
  RbpfStart start;
  if (!resume) return start;
  if (resume->grid.resolution_m() != options.slam.grid.resolution_m) {
    char message[160];
    std::snprintf(message, sizeof(message),
                  "saved map has %g m cells, the options ask for %g m (slam.grid.resolution_m)",
                  resume->grid.resolution_m(), options.slam.grid.resolution_m);
    throw InputError(resume->file.empty() ? "resumed state" : resume->file, 0, "resolution_m",
                     message);
  }
  start.pose = resume->pose;
  start.grid = resume->grid;
  start.odometry = resume->odometry;
  return start;
}

// Why a log gave no scan to map: one error naming what is missing.
[[noreturn]] void fail_without_scans(const SlamEstimate& estimate, const std::string& log,
                                     bool resumed) {
  if (estimate.scans_without_odometry > 0) {
    throw InputError(log, 0, "odometry",
                     "log has laser scans but no odometry; run without odometry with --set "
                     "slam.motion_source=none");
  }
  if (resumed && estimate.other_laser_scans > 0) {
    throw InputError(log, 0, estimate.laser,
                     "log holds no scans of laser '" + estimate.laser +
                         "', which the resumed map was built from");
  }
  throw InputError(log, 0, "", "log holds no laser scans");
}

// The estimate's scans as the map and the refinement read them; a resumed run's map lies under.
RefinementInput refinement_input(const SlamEstimate& estimate, const SlamJobOptions& options,
                                 const std::optional<SlamState>& resume) {
  RefinementInput input;
  input.trajectory = estimate.trajectory;
  input.odometry = estimate.odometry;
  input.map_scans = estimate.map_scans;
  input.laser = estimate.laser;
  input.with_odometry = options.slam.motion_source == MotionSource::kOdometry;
  input.prior_map = resume ? &resume->grid : nullptr;
  return input;
}

// The map of the estimate's map scans at their poses (with the distance field the refinement
// matches against), or the best particle's when there was no back end.
MatchableMap estimate_map(const SourceOpener& open, const SlamEstimate& estimate,
                          const RefinementInput& input, const RbpfOptions& slam) {
  if (!estimate.graph && estimate.filter_map) return *estimate.filter_map;
  return build_map_at(open, input, slam);
}

void set_estimate_metrics(const SlamEstimate& estimate, const SlamJobOptions& options,
                          Metrics& metrics) {
  metrics.set("method", options.method == SlamMethod::kGraph ? "graph" : "filter");
  metrics.set("scans", estimate.scans);
  metrics.set("particles", options.method == SlamMethod::kGraph ? 0 : options.slam.particles);
  if (estimate.filter) {
    const RbpfStatistics& statistics = *estimate.filter;
    metrics.set("updates", statistics.updates);
    metrics.set("resamplings", statistics.resamplings);
    metrics.set("proposals", statistics.proposals);
    metrics.set("fallback_proposals", statistics.fallback_proposals);
    metrics.set("degenerate_matches", statistics.degenerate_matches);
    metrics.set("tracked_scans", statistics.tracked_scans);
    double neff_min = 1e300;
    double neff_sum = 0.0;
    for (const NeffSample& sample : statistics.neff) {
      neff_min = std::min(neff_min, sample.neff);
      neff_sum += sample.neff;
    }
    metrics.set("neff_min", neff_min);
    metrics.set("neff_mean", neff_sum / static_cast<double>(statistics.neff.size()));
    metrics.set("neff_final", statistics.neff.back().neff);
  } else {
    metrics.set("updates", estimate.map_scans.size());
  }
  if (estimate.graph) {
    const GraphSlamStatistics& graph = estimate.graph->statistics();
    metrics.set("graph_nodes", graph.nodes);
    metrics.set("graph_submaps", graph.submaps);
    metrics.set("graph_optimizations", graph.optimizations);
    metrics.set("loop_closure_searches", graph.closure_searches);
    metrics.set("loop_closure_matches", graph.closure_matches);
    metrics.set("loop_closures", graph.closures_taken);
    std::size_t rejected = 0;
    for (const LoopClosureEvent& closure : estimate.graph->loop_closures()) {
      if (closure.weight < LoopClosureMark::kDownWeightedBelow) ++rejected;
    }
    metrics.set("loop_closures_down_weighted", rejected);
    metrics.set("loop_closure_search_time_s", graph.search_s);
    metrics.set("graph_optimization_time_s", graph.optimization_s);
  }
  metrics.set("scans_without_odometry", estimate.scans_without_odometry);
  metrics.set("other_laser_scans", estimate.other_laser_scans);
}

// The estimate's trajectory and map, after the scan-to-map refinement when it is enabled.
struct FinalRun {
  Trajectory trajectory;
  OccupancyGrid grid;
  RefinementResult refinement;
};

FinalRun finish_estimate(const SourceOpener& open, const SlamEstimate& estimate,
                         const SlamJobOptions& options, const std::optional<SlamState>& resume) {
  const RefinementInput input = refinement_input(estimate, options, resume);
  MatchableMap map = estimate_map(open, estimate, input, options.slam);
  FinalRun run;
  run.trajectory = estimate.trajectory;
  run.grid = std::move(map.grid);
  if (!options.refinement.enabled) return run;
  run.refinement = refine_trajectory(open, input, map.field, options.slam, options.refinement);
  if (run.refinement.passes > 0) {
    run.trajectory = run.refinement.trajectory;
    run.grid = std::move(run.refinement.grid);
  }
  return run;
}

// What a later --resume continues from: the map, the last pose and odometry, the whole path.
SlamState make_state(FinalRun run, const SlamEstimate& estimate, const SlamJobOptions& options,
                     const std::optional<SlamState>& resume, const Trajectory& whole) {
  SlamState state;
  state.grid = std::move(run.grid);
  state.pose = run.trajectory.back().pose;
  if (options.slam.motion_source == MotionSource::kOdometry) {
    state.odometry = estimate.last_odometry;
  }
  state.motion_source = motion_source_name(options.slam.motion_source);
  state.laser_sensor = estimate.laser;
  state.scans = (resume ? resume->scans : 0) + estimate.scans;
  state.updates = (resume ? resume->updates : 0) + estimate.map_scans.size();
  state.trajectory = whole;
  return state;
}

// The live page's frames from the filter after every scan (--serve); nothing without a page.
std::function<void(const Rbpf&, double)> filter_live_publisher(LiveFeed* live,
                                                               const MapExportOptions& map_export) {
  if (live == nullptr) return {};
  auto publisher = std::make_shared<RbpfLivePublisher>();
  return [live, publisher, &map_export](const Rbpf& filter, double timestamp_s) {
    publisher->publish(*live, filter, timestamp_s, map_export);
  };
}

// The live page's frames from the graph after every scan (--serve); nothing without a page.
std::function<void(const GraphSlam&, const ScansOnNodes&)> graph_live_publisher(
    LiveFeed* live, const MapExportOptions& map_export) {
  if (live == nullptr) return {};
  auto publisher = std::make_shared<GraphLivePublisher>();
  return [live, publisher, &map_export](const GraphSlam& graph, const ScansOnNodes& scans) {
    publisher->publish(*live, graph, scans, map_export);
  };
}

}  // namespace

SlamJobResult run_slam_job(const SourceOpener& open, const SlamJobOptions& options,
                           const std::optional<SlamState>& resume, const ProgressCallback& progress,
                           LiveFeed* live) {
  options.validate();
  const auto start_time = std::chrono::steady_clock::now();
  SlamEstimatorSetup setup{
      &options.slam,
      &options.local_slam,
      &options.back_end,
      options.back_end_enabled,
      options.laser_sensor.empty() && resume ? resume->laser_sensor : options.laser_sensor,
      resume_start(options, resume),
      progress,
      filter_live_publisher(live, options.map_export),
      graph_live_publisher(live, options.map_export)};
  SlamEstimate estimate = options.method == SlamMethod::kGraph
                              ? run_graph_estimate(open, setup)
                              : run_filter_estimate(open, std::move(setup));
  if (estimate.scans == 0) fail_without_scans(estimate, open()->name(), resume.has_value());
  const double estimate_s = seconds_since(start_time);
  SlamJobResult result;
  if (estimate.filter) result.statistics = *estimate.filter;
  if (estimate.graph) {
    result.graph = estimate.graph->statistics();
    result.loop_closures = estimate.graph->loop_closures();
    result.loop_closure_marks = loop_closure_marks(*estimate.graph);
  }
  result.filter_trajectory = estimate.front_end;
  result.odometry = estimate.odometry;
  result.scans = estimate.scans;
  FinalRun run = finish_estimate(open, estimate, options, resume);
  const double wall_s = seconds_since(start_time);
  if (resume) result.trajectory = resume->trajectory;
  result.trajectory.insert(result.trajectory.end(), run.trajectory.begin(), run.trajectory.end());
  const RefinementResult refinement = run.refinement;
  const double run_length_m = path_length_m(run.trajectory);
  result.state = make_state(std::move(run), estimate, options, resume, result.trajectory);

  Metrics& metrics = result.metrics;
  set_estimate_metrics(estimate, options, metrics);
  metrics.set("resumed", resume.has_value());
  metrics.set("motion_source", motion_source_name(options.slam.motion_source));
  metrics.set("laser_sensor", estimate.laser);
  metrics.set("refinement_passes", refinement.passes);
  metrics.set("refinement_constraints", refinement.constraints);
  metrics.set("refinement_chi2_before", refinement.chi_squared_before);
  metrics.set("refinement_chi2_after", refinement.chi_squared_after);
  metrics.set("filter_time_s", estimate_s);
  metrics.set("wall_time_s", wall_s);
  metrics.set("scans_per_second", static_cast<double>(estimate.scans) / std::max(wall_s, 1e-9));
  metrics.set("trajectory_length_m", run_length_m);
  metrics.set("odometry_length_m", path_length_m(result.odometry));
  metrics.set("resolution_m", options.slam.grid.resolution_m);
  metrics.set("map_tiles", result.state.grid.allocated_tile_count());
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
    std::size_t index = result.trajectory.size() - result.scans;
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

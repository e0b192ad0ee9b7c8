#include "laserslam/pipelines/slam/slam_job_report.h"

#include "laserslam/pipelines/outputs/run_report.h"

namespace laserslam {

RunReport slam_run_report(const SlamJobResult& result, const SlamJobOptions& options) {
  RunReport run;
  run.title = "slam";
  run.command = "slam";
  run.frame = log_frame("log", result.trajectory);  // odometry is empty with --no-odometry
  run.map = grid_report_map(result.state.grid, options.map_export);
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.trajectory},
                      {"filter (best particle)", TrajectoryRole::kOther, result.filter_trajectory},
                      {"odometry", TrajectoryRole::kOdometry, result.odometry}};
  run.metrics = result.metrics;
  // The graph method has no filter, hence no N_eff: its time line shows the closures alone.
  if (result.statistics.neff.empty() && !result.loop_closure_marks.empty()) {
    run.series.push_back(loop_closure_timeline(result.loop_closure_marks));
  } else {
    run.series.push_back(neff_timeline(result.statistics));
  }
  run.events = resampling_events(result.statistics);
  for (ReportEvent& closure : loop_closure_events(result.loop_closure_marks)) {
    run.events.push_back(std::move(closure));
  }
  return run;
}

RunReport localize_run_report(const LocalizeJobResult& result, const OccupancyGrid& map,
                              const LocalizeJobOptions& options) {
  RunReport run;
  run.title = "localize";
  run.command = "localize";
  run.map = grid_report_map(map, options.map_export);
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.trajectory},
                      {"odometry", TrajectoryRole::kOdometry, result.odometry}};
  run.metrics = result.metrics;
  run.series.push_back(neff_timeline(result.statistics));
  run.events = resampling_events(result.statistics);
  return run;
}

}  // namespace laserslam

#include "laserslam/pipelines/helmet/headslam_job_report.h"

#include "laserslam/io/number_format.h"
#include "laserslam/pipelines/outputs/run_report.h"

namespace laserslam {
namespace {

ReportPointSet marker_points(const MarkerErrorReport& markers) {
  ReportPointSet set{"markers (estimate → surveyed)", "#f08c00", {}};
  for (const MarkerErrorEntry& e : markers.markers) {
    set.points.push_back({e.id,
                          e.estimated_m,
                          e.surveyed_m,
                          {{"time", format_fixed(e.timestamp_s, 2) + " s"},
                           {"error", format_metres(e.error_m)},
                           {"cumulative error", format_metres(e.cumulative_error_m)}}});
  }
  return set;
}

ReportSeries marker_error_bars(const MarkerErrorReport& markers) {
  ReportSeries series;
  series.title = "error at each marker";
  series.x_label = "marker, in the order passed";
  series.y_label = "error (m)";
  series.bars = true;
  ReportLine line{"error", {}, {}};
  for (std::size_t i = 0; i < markers.markers.size(); ++i) {
    series.categories.push_back(markers.markers[i].id);
    line.x.push_back(static_cast<double>(i));
    line.y.push_back(markers.markers[i].error_m);
  }
  series.lines.push_back(std::move(line));
  return series;
}

}  // namespace

RunReport headslam_run_report(const HeadSlamResult& result, const HeadSlamOptions& options,
                              const std::optional<MarkerErrorReport>& markers) {
  RunReport run;
  run.title = "headslam";
  run.command = "headslam";
  run.frame = log_frame("log", result.trajectory);
  run.map = grid_report_map(result.grid, options.map_export);
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.trajectory},
                      {"odometry", TrajectoryRole::kOdometry, result.odometry}};
  if (!result.truth.empty()) {
    run.trajectories.push_back({"truth", TrajectoryRole::kTruth, result.truth});
    run.series.push_back(position_error_series(run.trajectories, result.truth));
  }
  if (markers) {
    run.point_sets.push_back(marker_points(*markers));
    run.series.push_back(marker_error_bars(*markers));
  }
  run.metrics = result.metrics;
  run.series.push_back(neff_timeline(result.statistics));
  run.events = resampling_events(result.statistics);
  return run;
}

}  // namespace laserslam

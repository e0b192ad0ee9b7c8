#include "laserslam/pipelines/outputs/run_report.h"

#include <algorithm>
#include <cmath>

#include "laserslam/io/number_format.h"
#include "laserslam/report/report_map.h"

namespace laserslam {

ReportMap grid_report_map(const OccupancyGrid& grid, const MapExportOptions& options) {
  return report_map(grid, raster_for(grid, options), options);
}

std::string log_frame(const std::string& kind, const Trajectory& trajectory) {
  if (trajectory.empty()) return "";
  return kind + " t0=" + format_fixed(trajectory.front().timestamp_s, 6);
}

ReportSeries neff_timeline(const RbpfStatistics& statistics) {
  ReportSeries series;
  series.title =
      "effective sample size (resamplings grey, loop closures red, down-weighted ones orange)";
  series.x_label = "time (s)";
  series.y_label = "N_eff (particles)";
  series.timeline = true;
  ReportLine line{"N_eff", {}, {}};
  for (const NeffSample& sample : statistics.neff) {
    line.x.push_back(sample.timestamp_s);
    line.y.push_back(sample.neff);
  }
  series.lines.push_back(std::move(line));
  return series;
}

std::vector<ReportEvent> resampling_events(const RbpfStatistics& statistics) {
  std::vector<ReportEvent> events;
  for (const NeffSample& sample : statistics.neff) {
    if (sample.resampled)
      events.push_back({"resampling", sample.timestamp_s, {}, {}, "", {}, true});
  }
  return events;
}

std::vector<ReportEvent> loop_closure_events(const std::vector<LoopClosureMark>& closures) {
  std::vector<ReportEvent> events;
  for (const LoopClosureMark& closure : closures) {
    const std::string status = closure.accepted() ? "accepted" : "down-weighted";
    events.push_back({"loop_closure", closure.timestamp_s, closure.node_pose, closure.matched_pose,
                      status + ", weight " + format_fixed(closure.weight, 2) + ", score " +
                          format_fixed(closure.score, 2),
                      closure.weight, closure.accepted()});
  }
  return events;
}

ReportSeries loop_closure_timeline(const std::vector<LoopClosureMark>& closures) {
  ReportSeries series;
  series.title = "loop closures (accepted red, down-weighted orange): match score";
  series.x_label = "time (s)";
  series.y_label = "score";
  series.timeline = true;
  ReportLine line{"score", {}, {}};
  for (const LoopClosureMark& closure : closures) {
    line.x.push_back(closure.timestamp_s);
    line.y.push_back(closure.score);
  }
  series.lines.push_back(std::move(line));
  return series;
}

ReportSeries position_error_series(const std::vector<ReportTrajectory>& trajectories,
                                   const Trajectory& truth) {
  ReportSeries series;
  series.title = "position error against the truth";
  series.x_label = "time (s)";
  series.y_label = "error (m)";
  for (const ReportTrajectory& trajectory : trajectories) {
    if (trajectory.role == TrajectoryRole::kTruth || trajectory.role == TrajectoryRole::kReference)
      continue;
    ReportLine line{trajectory.name, {}, {}};
    std::size_t j = 0;
    for (const StampedPose2& pose : trajectory.poses) {
      while (j < truth.size() && truth[j].timestamp_s < pose.timestamp_s - 1e-3) ++j;
      if (j == truth.size()) break;
      if (std::abs(truth[j].timestamp_s - pose.timestamp_s) > 1e-3) continue;
      line.x.push_back(pose.timestamp_s);
      line.y.push_back((pose.pose.translation() - truth[j].pose.translation()).norm());
    }
    if (!line.x.empty()) series.lines.push_back(std::move(line));
  }
  return series;
}

std::string format_metres(double value_m) { return format_fixed(value_m, 3) + " m"; }

}  // namespace laserslam

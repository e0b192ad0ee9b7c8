#include "laserslam/pipelines/wheelchair/navigation_report.h"

#include <limits>

#include "laserslam/io/number_format.h"
#include "laserslam/pipelines/outputs/run_report.h"

namespace laserslam {
namespace {

// Estimated landmarks, each with the nearest true one (when given) as its reference.
ReportPointSet landmark_points(const std::vector<LandmarkEstimate>& landmarks,
                               const std::vector<Landmark>* truth) {
  ReportPointSet set{"landmarks", "#8a3ab9", {}};
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const LandmarkEstimate& l = landmarks[i];
    ReportPoint point{std::string(kind_name(l.kind)) + " " + std::to_string(i), l.mean, {}, {}};
    point.details.push_back({"hits", std::to_string(l.hits)});
    point.details.push_back(
        {"σ", format_metres(std::sqrt(std::max(l.covariance.trace(), 0.0) / 2.0))});
    if (truth != nullptr && !truth->empty()) {
      double best = std::numeric_limits<double>::infinity();
      for (const Landmark& t : *truth) {
        const double d = (t.position_m - l.mean).norm();
        if (d < best) {
          best = d;
          point.reference_m = t.position_m;
        }
      }
      point.details.push_back({"error to nearest true landmark", format_metres(best)});
    }
    set.points.push_back(std::move(point));
  }
  return set;
}

}  // namespace

RunReport fastslam_run_report(const FastSlamJobResult& result, const FastSlamJobOptions& options,
                              const std::vector<Landmark>* landmark_truth) {
  RunReport run;
  run.title = "fastslam";
  run.command = "fastslam";
  run.frame = log_frame("log", result.odometry);
  run.map = grid_report_map(result.map, options.map_export);
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.estimate},
                      {"odometry", TrajectoryRole::kOdometry, result.odometry}};
  if (!result.truth.empty()) {
    run.trajectories.push_back({"truth", TrajectoryRole::kTruth, result.truth});
    run.series.push_back(position_error_series(run.trajectories, result.truth));
  }
  run.point_sets.push_back(landmark_points(result.landmarks, landmark_truth));
  run.metrics = result.metrics;
  return run;
}

RunReport navigation_run_report(const NavigationRunResult& result, const NavigationSite& site) {
  RunReport run;
  run.title = "navigate";
  run.command = "navigate";
  run.map = grid_report_map(result.laser_map, MapExportOptions{});
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.estimate},
                      {"odometry", TrajectoryRole::kOdometry, result.odometry}};
  if (!result.truth.empty()) {  // a device platform need not report its truth
    run.trajectories.push_back({"truth", TrajectoryRole::kTruth, result.truth});
    run.series.push_back(position_error_series(run.trajectories, result.truth));
  }
  run.shapes.push_back({"planned paths", "#008b8b", false, result.planned_paths});
  run.shapes.push_back({"shortest path", "#b8860b", false, {result.shortest_waypoints}});
  run.point_sets.push_back(landmark_points(result.landmarks, &site.landmarks));
  ReportPointSet goal{"start and goal", "#000000", {}};
  goal.points.push_back({"start", result.task.start.translation(), {}, {}});
  goal.points.push_back(
      {"goal", result.task.goal, {}, {{"reached", result.reached ? "yes" : "no"}}});
  run.point_sets.push_back(std::move(goal));
  run.metrics = result.metrics;
  return run;
}

}  // namespace laserslam

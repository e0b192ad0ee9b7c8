#include "laserslam/pipelines/outputs/job_reports.h"

#include <limits>

#include "laserslam/io/number_format.h"
#include "laserslam/pipelines/wheelchair/navigation_report.h"
#include "laserslam/pipelines/outputs/run_report.h"
#include "laserslam/report/report_map.h"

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

RunReport lawn_run_report(const LawnJobResult& result, const LawnJobOptions& options) {
  RunReport run;
  run.title = "lawn";
  run.command = "lawn";
  run.map = grid_report_map(result.level_map.grid(), options.map_export);
  run.trajectories = {{"stations", TrajectoryRole::kEstimate, result.trajectory}};
  ReportPointSet centres{"objects", "#e07b00", {}};
  ReportShapes outlines{"fitted rectangles", "#e07b00", true, {}};
  for (const LawnObject& object : result.objects) {
    const OrientedRectangle& r = object.fitted.rectangle;
    centres.points.push_back(
        {std::string(lawn_layer_name(object.layer)) + " " + std::to_string(object.id),
         r.center_m,
         {},
         {{"length", format_metres(r.length_m)},
          {"width", format_metres(r.width_m)},
          {"height", format_metres(object.height_m)},
          {"fit rms", format_metres(object.fitted.rms_residual_m)},
          {"points", std::to_string(object.points)}}});
    const auto corners = r.corners();
    outlines.polylines.emplace_back(corners.begin(), corners.end());
  }
  run.point_sets.push_back(std::move(centres));
  run.shapes.push_back(std::move(outlines));
  run.metrics = result.metrics;
  return run;
}

RunReport eval_run_report(const EvalJobResult& result) {
  RunReport run;
  run.title = "eval: " + result.estimate.path;
  run.command = "eval";
  run.trajectories = {{"estimate", TrajectoryRole::kEstimate, result.estimate.poses}};
  if (result.ate) {
    run.trajectories.push_back({"estimate aligned onto the reference", TrajectoryRole::kOther,
                                result.ate->aligned_estimate});
    ReportSeries ate{"absolute trajectory error after alignment",
                     "time (s)",
                     "error (m)",
                     false,
                     false,
                     {},
                     {{"position error", {}, {}}}};
    for (const AbsolutePoseError& e : result.ate->errors) {
      ate.lines[0].x.push_back(e.timestamp_s);
      ate.lines[0].y.push_back(e.translation_m);
    }
    run.series.push_back(std::move(ate));
  }
  if (result.relations) {
    ReportSeries relations{"relation errors (Kümmerle et al. 2009), at each relation's first time",
                           "time (s)",
                           "error (m)",
                           false,
                           false,
                           {},
                           {{"translation", {}, {}}}};
    for (const RelationError& e : result.relations->errors) {
      relations.lines[0].x.push_back(e.timestamp1_s);
      relations.lines[0].y.push_back(e.translation_m);
    }
    run.series.push_back(std::move(relations));
  }
  run.metrics = result.metrics;
  return run;
}

RunReport experiment_run_report(const std::string& title, const Metrics& metrics,
                                std::vector<std::pair<std::string, RgbImage>> images,
                                std::string notes_markdown) {
  RunReport run;
  run.title = title;
  run.command = "experiment";
  run.metrics = metrics;
  run.images = std::move(images);
  run.notes = std::move(notes_markdown);
  return run;
}

}  // namespace laserslam

#include "laserslam/pipelines/lawn/lawn_job_report.h"

#include "laserslam/pipelines/outputs/run_report.h"

namespace laserslam {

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

}  // namespace laserslam

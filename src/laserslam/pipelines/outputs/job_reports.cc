#include "laserslam/pipelines/outputs/job_reports.h"

namespace laserslam {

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

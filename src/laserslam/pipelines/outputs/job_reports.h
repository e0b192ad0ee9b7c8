#pragma once

#include <optional>
#include <vector>

#include "laserslam/eval/eval_job.h"
#include "laserslam/eval/marker_error.h"
#include "laserslam/pipelines/wheelchair/fastslam_job.h"
#include "laserslam/pipelines/helmet/headslam_job.h"
#include "laserslam/pipelines/lawn/lawn_job.h"
#include "laserslam/pipelines/slam/localize_job.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What each job's report.html shows (docs/report.md): the job hands its result over, the report
// module draws it. Each is written by the job's output writer beside its other outputs.
RunReport slam_run_report(const SlamJobResult& result, const SlamJobOptions& options);
RunReport localize_run_report(const LocalizeJobResult& result, const OccupancyGrid& map,
                              const LocalizeJobOptions& options);
RunReport headslam_run_report(const HeadSlamResult& result, const HeadSlamOptions& options,
                              const std::optional<MarkerErrorReport>& markers);
RunReport fastslam_run_report(const FastSlamJobResult& result, const FastSlamJobOptions& options,
                              const std::vector<Landmark>* landmark_truth);
RunReport lawn_run_report(const LawnJobResult& result, const LawnJobOptions& options);
RunReport eval_run_report(const EvalJobResult& result);
// An experiment: its metrics, figures and report.md text.
RunReport experiment_run_report(const std::string& title, const Metrics& metrics,
                                std::vector<std::pair<std::string, RgbImage>> images,
                                std::string notes_markdown);

}  // namespace laserslam

#pragma once

#include <string>
#include <utility>
#include <vector>

#include "laserslam/eval/eval_job.h"
#include "laserslam/io/image.h"
#include "laserslam/io/metrics.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What eval's report.html shows (docs/report.md); each system's job has its own beside it
// (slam/slam_job_report.h, helmet/headslam_job_report.h, lawn/lawn_job_report.h,
// wheelchair/navigation_report.h).
RunReport eval_run_report(const EvalJobResult& result);
// An experiment: its metrics, figures and report.md text.
RunReport experiment_run_report(const std::string& title, const Metrics& metrics,
                                std::vector<std::pair<std::string, RgbImage>> images,
                                std::string notes_markdown);

}  // namespace laserslam

#pragma once

#include <optional>

#include "laserslam/eval/marker_error.h"
#include "laserslam/pipelines/helmet/headslam_job.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What the job's report.html shows (docs/report.md): the job hands its result over, the report
// module draws it; written by the job's output writer beside its other outputs.
RunReport headslam_run_report(const HeadSlamResult& result, const HeadSlamOptions& options,
                              const std::optional<MarkerErrorReport>& markers);

}  // namespace laserslam

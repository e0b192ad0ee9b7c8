#pragma once

#include "laserslam/pipelines/lawn/lawn_job.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What the job's report.html shows (docs/report.md): the job hands its result over, the report
// module draws it; written by the job's output writer beside its other outputs.
RunReport lawn_run_report(const LawnJobResult& result, const LawnJobOptions& options);

}  // namespace laserslam

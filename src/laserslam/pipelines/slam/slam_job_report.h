#pragma once

#include "laserslam/pipelines/slam/localize_job.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What the job's report.html shows (docs/report.md): the job hands its result over, the report
// module draws it; written by the job's output writer beside its other outputs.
RunReport slam_run_report(const SlamJobResult& result, const SlamJobOptions& options);
RunReport localize_run_report(const LocalizeJobResult& result, const OccupancyGrid& map,
                              const LocalizeJobOptions& options);

}  // namespace laserslam

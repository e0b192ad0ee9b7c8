#pragma once

#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What navigate's report.html shows: the laser map, the driven, estimated and dead-reckoned
// paths, every plan, the landmarks against the true ones (job_reports.cc).
RunReport navigation_run_report(const NavigationRunResult& result, const NavigationSite& site);

}  // namespace laserslam

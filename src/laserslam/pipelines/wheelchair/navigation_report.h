#pragma once

#include <vector>

#include "laserslam/pipelines/wheelchair/fastslam_job.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// What navigate's report.html shows: the laser map, the driven, estimated and dead-reckoned
// paths, every plan, the landmarks against the true ones.
RunReport navigation_run_report(const NavigationRunResult& result, const NavigationSite& site);
// What fastslam's report.html shows: the map, estimate, odometry (and truth), the landmarks.
RunReport fastslam_run_report(const FastSlamJobResult& result, const FastSlamJobOptions& options,
                              const std::vector<Landmark>* landmark_truth);

}  // namespace laserslam

#pragma once

#include <filesystem>

#include "laserslam/common/progress.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

// The demo (`laserslam demo`, scripts/demo): simulates the helmet walk through corridor-open
// in process, runs headslam on it with laserslam's defaults (and with the paper's settings for
// comparison), and writes into `directory` the map (map.pgm, map.yaml, map.png), the
// trajectory (trajectory.tum), truth.tum, markers.csv, the plots, report.md and metrics.json.
Metrics run_headslam_demo(const std::filesystem::path& directory,
                          const ProgressCallback& progress = {});

}  // namespace laserslam

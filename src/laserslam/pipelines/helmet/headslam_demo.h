#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "laserslam/common/progress.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

struct HeadSlamDemoOptions {
  std::uint64_t seed = 1;       // the simulator's and the filter's seed
  double max_duration_s = 0.0;  // > 0: the walk ends after this long (quick checks, tests)
  std::size_t particles = 0;    // > 0: replaces both settings' particle counts
  bool compare_paper = true;    // also run the paper's settings (map_paper_settings.png)

  void validate() const;
};

// The demo (`laserslam demo`, scripts/demo): simulates the helmet walk through corridor-open
// in process, runs headslam on it with laserslam's defaults (and with the paper's settings for
// comparison), and writes into `directory` the map (map.pgm, map.yaml, map.png), the
// trajectory (trajectory.tum), truth.tum, odometry.tum, markers.csv, marker_errors.png,
// position_error.png, report.md and metrics.json. Every file is written atomically after both
// runs are done. Returns the metrics written.
Metrics run_headslam_demo(const std::filesystem::path& directory,
                          const HeadSlamDemoOptions& options = {},
                          const ProgressCallback& progress = {});

}  // namespace laserslam

#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/io/image.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/lawn/lawn_job.h"

namespace laserslam {

// The thesis's two lawn experiments on the simulator's `lawn` scenario: (1) level 2D mapping of
// the table, (2) 2D mapping with 3D perception of the flower bed; each over `seeds` seeds at
// every GPS noise level, with and without refining the station poses by matching level scans;
// plus (3) a second pass with the flower bed moved. Measured dimensions beside the thesis's.
struct LawnExperimentOptions {
  int seeds = 10;
  std::uint64_t first_seed = 1;
  std::vector<double> gps_noise_m = {0.02, 0.05, 0.20, 0.50};
  double range_noise_m = 0.01;  // LMS200-like
  // The table and the flower bed stand where the scenario puts them (sim/scenario_options.h
  // LawnOptions: placed so that the route's scan points see every face of both).
  // Also run every setting with the station poses refined by matching level scans (slow: the
  // pairwise matches dominate the experiment's time).
  bool refinement_runs = true;
  // Part 3: the flower bed's place in a second pass (the first has it at the scenario's).
  bool moved_bed_pass = true;
  double moved_bed_x_m = 9.0;
  double moved_bed_y_m = 7.0;
  double moved_bed_yaw_deg = 90.0;
  // The lawn job; the rig, GPS antenna and map origin are taken from the scenario.
  LawnJobOptions job;
  // Worker threads for the runs over seeds and noise levels (0: all cores); never changes the
  // results.
  std::size_t threads = 0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("seeds", seeds);
    v("first_seed", first_seed);
    v("gps_noise_m", gps_noise_m);
    v("range_noise_m", range_noise_m);
    v("refinement_runs", refinement_runs);
    v("moved_bed_pass", moved_bed_pass);
    v("moved_bed_x_m", moved_bed_x_m);
    v("moved_bed_y_m", moved_bed_y_m);
    v("moved_bed_yaw_deg", moved_bed_yaw_deg);
    v("job", job);
    v("threads", threads);
  }
  void validate() const;
};

// One object's measurement against the truth (mm); found = false when no object was there.
struct Measured {
  bool found = false;
  double length_mm = 0.0;
  double width_mm = 0.0;
  double center_error_mm = 0.0;
};

// Errors over the seeds of one setting.
struct DimensionStats {
  int runs = 0;
  int found = 0;
  double length_mean_mm = 0.0;  // mean measured length
  double width_mean_mm = 0.0;
  double length_mean_error_mm = 0.0;  // mean signed error
  double width_mean_error_mm = 0.0;
  double worst_error_mm = 0.0;  // largest |error| of length or width over the runs
  double center_rms_error_mm = 0.0;
};

struct LawnExperimentResult {
  Metrics metrics;
  std::string report_markdown;
  std::vector<std::pair<std::string, RgbImage>> images;  // file name, picture
};

LawnExperimentResult run_lawn_experiment(const LawnExperimentOptions& options,
                                         const ProgressCallback& progress = {});

// report.md, the PNGs and metrics.json, each atomically.
void write_lawn_experiment(const std::filesystem::path& directory,
                           const LawnExperimentResult& result);

}  // namespace laserslam

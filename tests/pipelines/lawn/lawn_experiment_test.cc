// The thesis's lawn experiments on the simulator's `lawn` scenario (a short run: two seeds at
// 2 cm GPS noise, no refinement; bench/lawn_accuracy_runner runs the full sweep).
#include "laserslam/pipelines/lawn/lawn_experiment.h"

#include <gtest/gtest.h>

namespace laserslam {
namespace {

TEST(LawnExperiment, TableAndFlowerBedSizesOnTheSimulatedLawnForTwoSeeds) {
  LawnExperimentOptions options;
  options.seeds = 2;
  options.gps_noise_m = {0.02};
  options.refinement_runs = false;
  options.moved_bed_pass = true;
  const LawnExperimentResult result = run_lawn_experiment(options);
  const Metrics& m = result.metrics;
  // Experiment 1, level 2D mapping: the table (1050 × 350 mm) within ±10 mm in both runs.
  EXPECT_EQ(m.number("gps_2cm_table_found_runs"), 2.0);
  EXPECT_LE(m.number("gps_2cm_table_worst_error_mm"), 10.0);
  EXPECT_LE(m.number("gps_2cm_table_center_rms_error_mm"), 30.0);
  // Experiment 2, with 3D perception: the flower bed (2280 × 1030 mm) within ±15 mm...
  EXPECT_EQ(m.number("gps_2cm_bed_found_runs"), 2.0);
  EXPECT_LE(m.number("gps_2cm_bed_worst_error_mm"), 15.0);
  // The stations against the truth. Each station's pose is the mean of the fixes taken while
  // the mower stands there, so it must beat one fix: a single 2 cm fix errs by 2√2 = 28 mm rms
  // in the plane, the mean of n fixes by 28/√n mm. Below σ = 20 mm rms, and no station beyond
  // 2σ, can only hold when the fixes are averaged (and the stations matched to their scans);
  // above 0.5 mm says the noise is really there.
  const double sigma_mm = 1000.0 * options.gps_noise_m.front();
  EXPECT_GT(m.number("gps_2cm_station_error_rms_mm"), 0.5);
  EXPECT_LT(m.number("gps_2cm_station_error_rms_mm"), sigma_mm);
  EXPECT_LT(m.number("gps_2cm_station_error_worst_mm"), 2.0 * sigma_mm);
  // ...and nothing at its place in the level scans alone.
  EXPECT_EQ(m.number("level_only_runs"), 2.0);
  EXPECT_EQ(m.number("bed_seen_level_only_runs"), 0.0);
  EXPECT_FALSE(m.contains("gps_2cm_bed_refined_found_runs"));
  // A second pass with the bed moved: found at the new place only.
  EXPECT_EQ(m.number("moved_bed_passes"), 2.0);
  EXPECT_EQ(m.number("moved_bed_found_at_new_place"), 1.0);
  EXPECT_EQ(m.number("moved_bed_found_at_old_place"), 0.0);
  EXPECT_LT(m.number("moved_bed_old_footprint_low_cells"),
            0.05 * m.number("moved_bed_new_footprint_low_cells"));
  // The report puts the thesis's figures beside ours.
  EXPECT_NE(result.report_markdown.find("| 1050 × 350 | 1043 × 350 |"), std::string::npos);
  EXPECT_NE(result.report_markdown.find("| 2280 × 1030 | 2265 × 1014 |"), std::string::npos);
  EXPECT_EQ(result.images.size(), 3U);  // level, tilted, moved bed
}

// The runs over seeds go in parallel; each writes only its own results and the statistics are
// gathered in seed order, so the thread count changes nothing (a short run: 5 cm GPS, two seeds).
TEST(LawnExperiment, ResultsDoNotDependOnTheThreadCount) {
  LawnExperimentOptions options;
  options.seeds = 2;
  options.gps_noise_m = {0.05};
  options.refinement_runs = false;
  options.moved_bed_pass = false;
  options.threads = 1;
  const LawnExperimentResult one = run_lawn_experiment(options);
  options.threads = 2;
  const LawnExperimentResult two = run_lawn_experiment(options);
  EXPECT_EQ(one.report_markdown, two.report_markdown);
  auto without_time = [](const Metrics& metrics) {
    auto values = metrics.values();
    values.erase("wall_time_s");
    return values;
  };
  EXPECT_EQ(without_time(one.metrics), without_time(two.metrics));
  ASSERT_EQ(one.images.size(), two.images.size());
  for (std::size_t i = 0; i < one.images.size(); ++i) {
    EXPECT_EQ(one.images[i].first, two.images[i].first);
    EXPECT_EQ(one.images[i].second.pixels, two.images[i].second.pixels) << one.images[i].first;
  }
}

}  // namespace
}  // namespace laserslam

// The wheelchair system on its simulated site (wheelchair-outdoor): FastSLAM localization against
// the simulator's truth, and the closed loop (localization → steering → navigation) on seeded
// tasks. The full figures (more seeds, all 20 navigation tasks) are in bench/.
#include <gtest/gtest.h>

#include <iostream>

#include "laserslam/pipelines/wheelchair/fastslam_job.h"
#include "laserslam/pipelines/wheelchair/landmark_truth.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

ScenarioOptions wheelchair(std::uint64_t seed) {
  ScenarioOptions scenario = scenario_defaults("wheelchair-outdoor");
  scenario.seed = seed;
  return scenario;
}

FastSlamJobResult run_loop(FastSlamAssociation association, std::uint64_t seed) {
  ScenarioOptions scenario = wheelchair(seed);
  // The scenario's wheel odometry (0.5 % scale error, 1 % turn scale error, random walk noise)
  // and 2.5 scans a second (a quarter of the LMS100's rate) to keep the test short.
  scenario.laser.scan_rate_hz = 2.5;
  ScenarioRun run = make_scenario(scenario);
  const auto truth = landmark_truth(run.world->world(), scenario.laser_mount.z_m);
  FastSlamJobOptions options;
  options.fastslam.particles = 20;
  options.fastslam.seed = seed;
  options.fastslam.association = association;
  options.fastslam.fastslam2 = true;
  return run_fastslam_job(*run.simulation, options, &truth);
}

TEST(WheelchairFastSlam, BeatsOdometryFiveFoldAroundTheBlockWithEitherAssociation) {
  // The 150 m loop with noisy wheel odometry (scale errors and noise): the odometry drifts by
  // metres; FastSLAM over CSS corners and poles must stay 5× closer to the
  // truth, and its landmark map within decimetres of the world's true corners and poles.
  for (const auto association :
       {FastSlamAssociation::kLocation, FastSlamAssociation::kMaximumLikelihood}) {
    const Metrics m = run_loop(association, 1).metrics;
    const char* name = association == FastSlamAssociation::kLocation ? "location" : "ML";
    std::cout << name << ": trajectory RMSE " << m.number("trajectory_rmse_m") << " m, odometry "
              << m.number("odometry_rmse_m") << " m, landmark RMSE " << m.number("landmark_rmse_m")
              << " m, " << m.number("landmarks_matched") << " matched, "
              << m.number("landmarks_spurious") << " spurious\n";
    EXPECT_GT(m.number("odometry_rmse_m"), 1.0) << name << ": the odometry must drift";
    EXPECT_LT(m.number("trajectory_rmse_m") * 5.0, m.number("odometry_rmse_m")) << name;
    EXPECT_LT(m.number("landmark_rmse_m"), 0.15) << name;
    EXPECT_LT(m.number("landmark_rmse_m") * 5.0, m.number("odometry_rmse_m")) << name;
    EXPECT_GE(m.number("landmarks_matched"), 20.0) << name;
    EXPECT_LE(m.number("landmarks_spurious"), 0.2 * m.number("landmarks_mapped")) << name;
  }
}

TEST(WheelchairNavigation, SeededTasksAreReachedWithoutCollisionsOnNearShortestPaths) {
  // A few of the bench's seeded start/goal pairs, kept short for the test's run time.
  NavigationRunOptions options;
  options.min_task_distance_m = 12.0;
  options.max_task_distance_m = 25.0;
  const ScenarioOptions scenario = wheelchair(1);
  const NavigationSite site = make_navigation_site(scenario, options);
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    const auto task = random_task(site, options, seed);
    ASSERT_TRUE(task) << seed;
    ScenarioOptions seeded = wheelchair(seed);
    options.fastslam.seed = seed;
    const NavigationRunResult result = run_navigation(seeded, site, *task, options);
    std::cout << "seed " << seed << ": " << result.summary() << "\n";
    EXPECT_TRUE(result.reached) << seed << ": " << result.summary();
    EXPECT_EQ(result.collisions, 0U) << seed;
    ASSERT_GT(result.shortest_length_m, 10.0) << seed;
    EXPECT_LE(result.driven_length_m, 1.15 * result.shortest_length_m) << seed;
    EXPECT_LT(result.metrics.number("localization_max_error_m"), 0.5) << seed;
  }
}

TEST(WheelchairNavigation, GoalInsideABuildingOrOutsideTheSiteHasNoPath) {
  NavigationRunOptions options;
  const NavigationSite site = make_navigation_site(wheelchair(1), options);
  const auto task = random_task(site, options, 1);
  ASSERT_TRUE(task);
  const Eigen::Vector2d start = task->start.translation();
  EXPECT_EQ(shortest_path(site, start, {1e4, 1e4}).status, PlanStatus::kGoalOutside);
  EXPECT_EQ(shortest_path(site, start, {17.0, 22.0}).status, PlanStatus::kGoalBlocked)
      << "the middle of building b1";
  EXPECT_EQ(shortest_path(site, start, task->goal).status, PlanStatus::kFound);
}

}  // namespace
}  // namespace laserslam

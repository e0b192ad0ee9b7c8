// Helmet SLAM end to end on short simulated walks: the pipeline's accuracy against the
// simulator's truth with ideal and with step odometry, what attitude projection is worth with a
// tilted head (negative control), determinism, and bad input.
#include "laserslam/pipelines/helmet/headslam_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "laserslam/common/error.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/helmet/time_limited_source.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

struct Walk {
  HeadSlamResult result;
  MarkerErrorReport markers;
};

// Simulates the first `duration_s` of a scenario (seed 1) and runs headslam on it, with the
// projection set to the helmet's geometry as the wearer would measure it.
Walk walk(const std::string& scenario_name, HeadSlamOptions options, double duration_s,
          const std::function<void(ScenarioOptions&)>& tweak = {}) {
  ScenarioOptions scenario = scenario_defaults(scenario_name);
  if (tweak) tweak(scenario);
  const ScenarioRun run = make_scenario(scenario);
  options.projection.laser_height_m = scenario.walker.head_height_m + scenario.laser_mount.z_m;
  options.projection.ceiling_height_m = scenario.ceiling_height_m;
  const double end_s = run.simulation->start_time_s() + duration_s;
  TimeLimitedSource limited(*run.simulation, end_s);
  Walk w;
  w.result = run_headslam({&limited}, options);
  std::vector<ReferenceMarker> markers = run.markers;
  std::erase_if(markers, [&](const ReferenceMarker& m) { return m.timestamp_s > end_s - 0.5; });
  w.markers = evaluate_headslam_markers(w.result, markers, "markers");
  return w;
}

// Few particles keep the tests fast (seconds under the sanitizers).
HeadSlamOptions fast(HeadSlamOptions options) {
  options.slam.particles = 5;
  options.slam.threads = 1;
  return options;
}

HeadSlamOptions with_ideal_odometry(HeadSlamOptions options) {
  options.odometry = HeadOdometrySource::kIdeal;
  return options;
}

// The first 15 s of corridor-open: about 14 m along the featureless corridor past 4 markers.
constexpr double kShortWalkS = 15.0;

// How far the estimate may wander when the scans hold nothing along the walk (a featureless
// corridor) and the odometry is exact: as far as the filter's own motion noise carries a
// particle. With srr metres of sigma per metre travelled, applied at updates every Δ metres,
// that is a random walk of σ = srr·√(L·Δ) over L metres; 3σ of it bounds an estimate that the
// matcher does not pull (the paper's matcher pulls it back by metres, the next test).
double motion_noise_bound_m(const HeadSlamOptions& options, double path_length_m) {
  const double update_m = options.slam.update.linear_update_m;
  return 3.0 * options.slam.motion.translation_per_translation *
         std::sqrt(path_length_m * update_m);
}

// The largest distance between dead-reckoned odometry and truth over the walk.
double odometry_max_error_m(const HeadSlamResult& result) {
  double worst = 0.0;
  for (std::size_t i = 0; i < result.odometry.size() && i < result.truth.size(); ++i) {
    worst = std::max(
        worst, (result.odometry[i].pose.translation() - result.truth[i].pose.translation()).norm());
  }
  return worst;
}

TEST(HeadSlam, IdealOdometryOnAShortCorridorWalkStaysCloseToTheSurveyedMarkers) {
  const Walk w =
      walk("corridor-open", fast(with_ideal_odometry(headslam_laserslam_options())), kShortWalkS);
  ASSERT_GE(w.markers.markers.size(), 4U);
  const double walked = w.result.metrics.number("true_path_length_m");
  EXPECT_LT(w.markers.max_error_m,
            motion_noise_bound_m(fast(headslam_laserslam_options()), walked));
  EXPECT_EQ(w.result.trajectory.size(), w.result.statistics.scans);
  EXPECT_EQ(w.result.truth.size(), w.result.trajectory.size());
  EXPECT_GT(w.result.statistics.updates, 10U);
  EXPECT_LT(w.result.metrics.number("max_position_error_m"), 0.5);
  EXPECT_EQ(std::get<std::string>(w.result.metrics.values().at("odometry_source")), "ideal");
}

TEST(HeadSlam, PaperSettingsShrinkTheFeaturelessCorridorEvenWithIdealOdometry) {
  // The helmet paper's finding: along a corridor without features GMapping's matcher pulls the
  // pose back (the map's unobserved edge acts as a wall), so odometry is not enough.
  const Walk w =
      walk("corridor-open", fast(with_ideal_odometry(headslam_paper_options())), kShortWalkS);
  EXPECT_GT(w.markers.max_error_m, 2.0);  // measured 3.6-6 m
  const Walk ours =
      walk("corridor-open", fast(with_ideal_odometry(headslam_laserslam_options())), kShortWalkS);
  EXPECT_GT(w.markers.max_error_m, 5.0 * ours.markers.max_error_m);
}

TEST(HeadSlam, StepLengthOdometryEndToEndFollowsTheWalk) {
  const Walk w = walk("corridor-open", fast(headslam_laserslam_options()), kShortWalkS);
  const double true_length = w.result.metrics.number("true_path_length_m");
  ASSERT_GT(true_length, 12.0);
  // Weinberg step lengths from the IMU alone: the distance walked within 5 % (measured 1.7 %).
  EXPECT_NEAR(w.result.metrics.number("step_odometry_distance_m"), true_length, 0.05 * true_length);
  // About 0.65 m per step at 1.2 m/s.
  EXPECT_GT(w.result.steps.size(), static_cast<std::size_t>(true_length / 0.9));
  EXPECT_LT(w.result.steps.size(), static_cast<std::size_t>(true_length / 0.45));
  // Along the featureless corridor the scans cannot shorten or stretch the walk, so SLAM keeps
  // the step odometry's error along it; it must not add more than its own motion noise.
  EXPECT_LT(w.markers.max_error_m,
            odometry_max_error_m(w.result) +
                motion_noise_bound_m(fast(headslam_laserslam_options()), true_length));
  EXPECT_EQ(std::get<std::string>(w.result.metrics.values().at("odometry_source")), "step");
}

TEST(HeadSlam, InARoomTheScansCorrectAWrongWalkingSpeed) {
  // Fixed-speed odometry at 2 m/s for a walker at 1.2 m/s: dead reckoning overshoots by
  // metres within 10 s. In the room the walls in view fix the pose: SLAM must beat the
  // odometry five-fold against the simulator's truth.
  HeadSlamOptions options = fast(headslam_laserslam_options());
  options.step.mode = StepOdometryMode::kFixedSpeed;
  options.step.walking_speed_mps = 2.0;
  const Walk w = walk("room", options, 10.0);
  const double odometry_error = odometry_max_error_m(w.result);
  EXPECT_GT(odometry_error, 2.0);
  EXPECT_LT(w.result.metrics.number("max_position_error_m"), odometry_error / 5.0);
}

TEST(HeadSlam, FixedSpeedOdometryMovesOnlyWhileWalking) {
  HeadSlamOptions options = fast(headslam_laserslam_options());
  options.step.mode = StepOdometryMode::kFixedSpeed;
  options.step.walking_speed_mps = 1.2;  // the simulated walker's nominal speed
  const Walk w = walk("corridor-open", options, kShortWalkS);
  const double true_length = w.result.metrics.number("true_path_length_m");
  // The walk starts with a 2 s standing pause: no motion then, then 1.2 m/s.
  EXPECT_NEAR(w.result.odometry.front().pose.x(), w.result.odometry[15].pose.x(), 1e-9);
  EXPECT_NEAR(w.result.metrics.number("odometry_length_m"), true_length, 0.15 * true_length);
  EXPECT_LT(w.markers.max_error_m, 0.6);
}

TEST(HeadSlam, LookingDownProjectionDropsTheFloorAndStaysOnTrack) {
  // The wearer looks down by 35 degrees: projected, the scans are horizontal again and the floor
  // hits ahead are dropped; unprojected, every range is stretched and the floor ahead reads as a
  // wall, so the estimate drifts along the corridor.
  const auto look_down = [](ScenarioOptions& s) { s.walker.head_pitch_offset_deg = 35.0; };
  const HeadSlamOptions projected = fast(with_ideal_odometry(headslam_laserslam_options()));
  HeadSlamOptions raw = projected;
  raw.project_attitude = false;
  const Walk with = walk("corridor-open", projected, kShortWalkS, look_down);
  const Walk without = walk("corridor-open", raw, kShortWalkS, look_down);
  EXPECT_GT(with.result.projection.floor, 1000U) << "looking down, the laser hits the floor";
  EXPECT_EQ(without.result.projection.floor, 0U);
  EXPECT_LT(with.markers.max_error_m,
            motion_noise_bound_m(projected, with.result.metrics.number("true_path_length_m")));
  EXPECT_GT(without.markers.max_error_m, 2.0 * with.markers.max_error_m);
}

TEST(HeadSlam, SameSeedSameResultWhateverTheThreadCount) {
  HeadSlamOptions one = fast(headslam_laserslam_options());
  HeadSlamOptions two = one;
  two.slam.threads = 2;
  const Walk a = walk("corridor-open", one, 6.0);
  const Walk b = walk("corridor-open", two, 6.0);
  ASSERT_EQ(a.result.trajectory.size(), b.result.trajectory.size());
  for (std::size_t i = 0; i < a.result.trajectory.size(); ++i) {
    EXPECT_EQ(a.result.trajectory[i].pose.x(), b.result.trajectory[i].pose.x()) << i;
    EXPECT_EQ(a.result.trajectory[i].pose.y(), b.result.trajectory[i].pose.y()) << i;
    EXPECT_EQ(a.result.trajectory[i].pose.theta(), b.result.trajectory[i].pose.theta()) << i;
  }
}

// Bad input through the HeadSlam interface (the CLI test covers the files).
ImuSample level_imu(double t) {
  ImuSample sample;
  sample.timestamp_s = t;
  sample.linear_acceleration_mps2 = {0.0, 0.0, 9.81};
  sample.orientation = Eigen::Quaterniond::Identity();
  return sample;
}

LaserScan scan_at(double t) {
  LaserScan scan;
  scan.timestamp_s = t;
  scan.angle_min_rad = -1.0;
  scan.angle_increment_rad = 0.01;
  scan.range_max_m = 4.0;
  scan.ranges_m.assign(201, 2.0F);
  return scan;
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(HeadSlam, ImuOutOfTimeOrderNamesFileAndLine) {
  HeadSlam slam(fast(headslam_laserslam_options()));
  slam.add_imu(level_imu(1.0), {"imu.log", 11});
  const std::string message = error_of([&] { slam.add_imu(level_imu(0.5), {"imu.log", 12}); });
  EXPECT_NE(message.find("imu.log:12"), std::string::npos) << message;
  EXPECT_NE(message.find("out of time order"), std::string::npos) << message;
  EXPECT_NE(message.find("line 11"), std::string::npos) << message;
}

TEST(HeadSlam, ImuWithoutOrientationIsAnError) {
  HeadSlam slam(fast(headslam_laserslam_options()));
  ImuSample sample = level_imu(1.0);
  sample.orientation.reset();
  const std::string message = error_of([&] { slam.add_imu(sample, {"imu.log", 3}); });
  EXPECT_NE(message.find("imu.log:3"), std::string::npos) << message;
  EXPECT_NE(message.find("no orientation"), std::string::npos) << message;
}

TEST(HeadSlam, ScanWithoutImuIsAnErrorUnlessSkipped) {
  HeadSlamOptions options = fast(headslam_laserslam_options());
  {
    HeadSlam slam(options);
    for (int i = 0; i <= 10; ++i) slam.add_imu(level_imu(0.01 * i), {"imu.log", 1U + i});
    const std::string message = error_of([&] {
      slam.add_scan(scan_at(5.0), {"laser.log", 40});
      slam.finish("laser.log");
    });
    EXPECT_NE(message.find("laser.log:40"), std::string::npos) << message;
    EXPECT_NE(message.find("no IMU orientation for the scan at t = 5.000 s"), std::string::npos)
        << message;
    EXPECT_NE(message.find("covers 0.000 s .. 0.100 s"), std::string::npos) << message;
  }
  options.skip_scans_without_imu = true;
  HeadSlam slam(options);
  for (int i = 0; i <= 10; ++i) slam.add_imu(level_imu(0.01 * i), {"imu.log", 1U + i});
  slam.add_scan(scan_at(0.05), {"laser.log", 1});
  slam.add_scan(scan_at(5.0), {"laser.log", 2});
  const HeadSlamResult result = slam.finish("laser.log");
  EXPECT_EQ(result.statistics.scans, 1U);
  EXPECT_EQ(result.metrics.number("scans_without_imu"), 1.0);
}

TEST(HeadSlam, LaserOutOfTimeOrderIsAnError) {
  HeadSlam slam(fast(headslam_laserslam_options()));
  slam.add_scan(scan_at(2.0), {"laser.log", 5});
  const std::string message = error_of([&] { slam.add_scan(scan_at(1.0), {"laser.log", 6}); });
  EXPECT_NE(message.find("laser.log:6"), std::string::npos) << message;
  EXPECT_NE(message.find("out of time order"), std::string::npos) << message;
}

}  // namespace
}  // namespace laserslam

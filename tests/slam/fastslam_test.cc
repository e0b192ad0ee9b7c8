// FastSLAM against ground truth: a wheelchair-like loop around a block with building corners and
// poles, noisy and biased wheel odometry. The filter must beat raw odometry by at least 5x and
// map landmarks to within a few centimetres, with either data association.
#include "laserslam/slam/fastslam.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/landmarks/landmark_extractor.h"
#include "support/synthetic_scene.h"

namespace laserslam {
namespace {

struct DrivenLoop {
  std::vector<StampedPose2> truth;
  std::vector<Pose2> odometry;  // integrated noisy odometry, same length
};

// Drives twice around the rectangle (2,2)-(22,14) at 0.2 m per step, turning at the corners.
DrivenLoop drive_loop(std::uint64_t seed, int laps = 2) {
  const std::vector<Eigen::Vector2d> waypoints = {{22, 2}, {22, 14}, {2, 14}, {2, 2}};
  Rng rng = make_rng(seed, 99);
  DrivenLoop run;
  Pose2 pose(2.0, 2.0, 0.0);
  Pose2 odometry = pose;
  run.truth.push_back({0.0, pose});
  run.odometry.push_back(odometry);
  double t = 0.0;
  for (int lap = 0; lap < laps; ++lap) {
    for (const auto& target : waypoints) {
      while ((target - pose.translation()).norm() > 0.3) {
        const Eigen::Vector2d to = target - pose.translation();
        const double error = normalize_angle(std::atan2(to.y(), to.x()) - pose.theta());
        const double turn = std::clamp(error, -0.25, 0.25);
        const double distance = std::abs(error) > 0.5 ? 0.05 : 0.2;
        const Pose2 delta(distance * std::cos(turn / 2), distance * std::sin(turn / 2), turn);
        pose = pose * delta;
        // Wheel odometry: 3 % scale error, 1°/m heading drift, and random noise.
        const double d = distance * 1.03 + 0.01 * distance * standard_normal(rng);
        const double dtheta = turn + deg_to_rad(1.0) * distance +
                              0.01 * std::abs(turn) * standard_normal(rng) +
                              0.005 * distance * standard_normal(rng);
        odometry = odometry * Pose2(d * std::cos(dtheta / 2), d * std::sin(dtheta / 2), dtheta);
        t += 0.2;
        run.truth.push_back({t, pose});
        run.odometry.push_back(odometry);
      }
    }
  }
  return run;
}

std::vector<Landmark> landmark_truth() {
  std::vector<Landmark> truth;
  const auto corner = [&](double x, double y) {
    Landmark l;
    l.position_m = {x, y};
    truth.push_back(l);
  };
  const auto pole = [&](double x, double y) {
    Landmark l;
    l.kind = LandmarkKind::kPole;
    l.position_m = {x, y};
    truth.push_back(l);
  };
  // The inner block's corners, buildings outside, and poles along the path.
  corner(6, 6), corner(18, 6), corner(18, 10), corner(6, 10);
  corner(-2, -2), corner(26, -2), corner(26, 18), corner(-2, 18), corner(12, -3), corner(12, 19);
  pole(8, 1), pole(14, 0.5), pole(20, 3.5), pole(23.5, 8), pole(20.5, 12.5), pole(13, 15),
      pole(5, 15.5), pole(0.5, 8);
  return truth;
}

double rmse(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

struct Result {
  double trajectory_rmse_m = 0.0;
  double odometry_rmse_m = 0.0;
  double landmark_rmse_m = 0.0;
  std::size_t landmarks = 0;
  std::size_t matched = 0;
  Trajectory trajectory;
};

std::ostream& operator<<(std::ostream& out, const Result& r) {
  return out << "trajectory RMSE " << r.trajectory_rmse_m << " m (odometry " << r.odometry_rmse_m
             << " m, " << r.odometry_rmse_m / r.trajectory_rmse_m << "x), landmark RMSE "
             << r.landmark_rmse_m << " m, " << r.matched << "/" << r.landmarks
             << " landmarks matched";
}

// Observations: every true landmark within 12 m and the 270° view, with 2 cm noise, plus one
// clutter detection every few scans.
Result run_filter(const FastSlamOptions& options, const DrivenLoop& run, std::uint64_t noise_seed) {
  const auto truth = landmark_truth();
  Rng rng = make_rng(noise_seed, 7);
  FastSlam slam(options, run.truth.front().pose);
  const SensorView view;
  for (std::size_t k = 1; k < run.truth.size(); ++k) {
    const Pose2& pose = run.truth[k].pose;
    std::vector<Landmark> observations;
    for (const auto& landmark : truth) {
      const Eigen::Vector2d z = pose.inverse() * landmark.position_m;
      if (z.norm() > 12.0 || std::abs(std::atan2(z.y(), z.x())) > deg_to_rad(135)) continue;
      Landmark o = landmark;
      o.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
      o.position_m = z + 0.02 * Eigen::Vector2d(standard_normal(rng), standard_normal(rng));
      observations.push_back(o);
    }
    if (uniform01(rng) < 0.3) {
      Landmark clutter;
      clutter.position_m = {1.0 + 8.0 * uniform01(rng), -4.0 + 8.0 * uniform01(rng)};
      clutter.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
      observations.push_back(clutter);
    }
    slam.step(run.truth[k].timestamp_s, Pose2::between(run.odometry[k - 1], run.odometry[k]),
              observations, view);
  }
  Result result;
  result.trajectory = slam.best_trajectory();
  std::vector<Eigen::Vector2d> estimated, odometry, actual;
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    estimated.push_back(result.trajectory[k].pose.translation());
    odometry.push_back(run.odometry[k].translation());
    actual.push_back(run.truth[k].pose.translation());
  }
  result.trajectory_rmse_m = rmse(estimated, actual);
  result.odometry_rmse_m = rmse(odometry, actual);
  std::vector<Eigen::Vector2d> mapped, true_positions;
  const auto landmarks = slam.best_landmarks();
  result.landmarks = landmarks.size();
  for (const auto& landmark : landmarks) {
    const Landmark* nearest = nullptr;
    for (const auto& t : truth) {
      if (t.kind != landmark.kind) continue;
      if (!nearest ||
          (t.position_m - landmark.mean).norm() < (nearest->position_m - landmark.mean).norm()) {
        nearest = &t;
      }
    }
    if (nearest && (nearest->position_m - landmark.mean).norm() < 1.0) {
      mapped.push_back(landmark.mean);
      true_positions.push_back(nearest->position_m);
    }
  }
  result.matched = mapped.size();
  result.landmark_rmse_m = mapped.empty() ? HUGE_VAL : rmse(mapped, true_positions);
  return result;
}

FastSlamOptions test_options(FastSlamAssociation association, bool fastslam2 = false) {
  FastSlamOptions options;
  options.particles = 30;
  options.fastslam2 = fastslam2;
  options.association = association;
  options.motion.alpha1_distance_per_m = 0.05;
  options.motion.heading_noise_per_m = 0.03;
  return options;
}

TEST(FastSlam, BeatsOdometryFiveFoldWithEitherAssociation) {
  const DrivenLoop run = drive_loop(1);
  for (const bool fastslam2 : {false, true}) {
    for (const auto association :
         {FastSlamAssociation::kLocation, FastSlamAssociation::kMaximumLikelihood}) {
      const Result r = run_filter(test_options(association, fastslam2), run, 2);
      std::cout << (fastslam2 ? "2.0 " : "1.0 ")
                << (association == FastSlamAssociation::kLocation ? "location: "
                                                                  : "maximum likelihood: ")
                << r << "\n";
      EXPECT_GT(r.odometry_rmse_m, 1.0) << "the odometry must drift for the test to mean anything";
      EXPECT_LT(r.trajectory_rmse_m * 5.0, r.odometry_rmse_m);
      EXPECT_LT(r.landmark_rmse_m, 0.25);
      EXPECT_GE(r.matched, 16U);
      EXPECT_LE(r.landmarks, 20U) << "clutter must be removed, not kept as landmarks";
    }
  }
}

TEST(FastSlam, FastSlam2ProposalNeedsFewerParticles) {
  const DrivenLoop run = drive_loop(3);
  FastSlamOptions options = test_options(FastSlamAssociation::kMaximumLikelihood, true);
  options.particles = 5;
  const Result two = run_filter(options, run, 4);
  std::cout << "FastSLAM 2.0, 5 particles: " << two << "\n";
  EXPECT_LT(two.trajectory_rmse_m * 5.0, two.odometry_rmse_m);
  EXPECT_LT(two.landmark_rmse_m, 0.15);
}

TEST(FastSlam, SameSeedSameResultForAnyThreadCount) {
  const DrivenLoop run = drive_loop(5, 1);
  const FastSlamOptions options = test_options(FastSlamAssociation::kMaximumLikelihood);
  const Result parallel = run_filter(options, run, 6);
  Result serial;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    serial = run_filter(options, run, 6);
  }
  ASSERT_EQ(parallel.trajectory.size(), serial.trajectory.size());
  for (std::size_t k = 0; k < serial.trajectory.size(); ++k) {
    ASSERT_EQ(parallel.trajectory[k].pose.x(), serial.trajectory[k].pose.x()) << k;
    ASSERT_EQ(parallel.trajectory[k].pose.theta(), serial.trajectory[k].pose.theta()) << k;
  }
  FastSlamOptions other = options;
  other.seed = 2;
  EXPECT_NE(run_filter(other, run, 6).trajectory.back().pose.x(),
            serial.trajectory.back().pose.x());
}

TEST(FastSlam, ResamplingSharesLandmarkStorage) {
  FastSlamOptions options;
  options.particles = 20;
  options.resample_threshold = 1.0;  // resample whenever the weights differ
  options.fastslam2 = false;
  options.motion.alpha1_distance_per_m = 1.0;  // spread the particles: decisive weights
  options.max_observation_range_m = 100.0;
  FastSlam slam(options);
  // 100 landmarks 0.5 m apart across the path, behind the laser's 270° view (so no step counts
  // them as missed).
  std::vector<Landmark> observations;
  for (int i = 0; i < 100; ++i) {
    Landmark l;
    l.position_m = {-30.0, -25.0 + 0.5 * i};
    l.covariance = Eigen::Matrix2d::Identity() * 1e-4;
    observations.push_back(l);
  }
  slam.step(0.1, Pose2(), observations, SensorView{});
  Landmark again = observations[50];
  again.position_m.x() -= 0.1;
  slam.step(0.2, Pose2(0.1, 0, 0), {again}, SensorView{});
  EXPECT_EQ(slam.resamplings(), 1U);
  // Copies of one particle share its whole landmark tree: fewer distinct trees than particles.
  const auto& particles = slam.particles();
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    bool seen = false;
    for (std::size_t j = 0; j < i; ++j) {
      if (particles[i].landmarks.shares_leaf_with(particles[j].landmarks, 0)) {
        seen = true;
        EXPECT_TRUE(particles[i].landmarks.shares_leaf_with(particles[j].landmarks, 50));
      }
    }
    distinct += seen ? 0 : 1;
  }
  EXPECT_EQ(particles[0].landmarks.size(), 100U);
  EXPECT_LT(distinct, particles.size() / 2) << "landmark trees copied instead of shared";
  // The next update copies only the observed landmark's path: the leaf of landmark 0 stays
  // shared with the particle's siblings.
  const auto before = slam.particles();
  again.position_m.x() -= 0.1;
  slam.step(0.3, Pose2(0.1, 0, 0), {again}, SensorView{});
  std::size_t still_shared = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    for (std::size_t j = 0; j < before.size(); ++j) {
      still_shared +=
          slam.particles()[i].landmarks.shares_leaf_with(before[j].landmarks, 0) ? 1 : 0;
    }
  }
  EXPECT_GE(still_shared, before.size());
}

TEST(FastSlam, ExtractedLandmarksFromScansCloseTheLoop) {
  // The whole front end: scans of a block world, CSS corners and poles, FastSLAM on top.
  testing::SyntheticScene world;
  world.add_box({6, 6}, {18, 10});
  world.add_polyline({{-2, -2}, {12, -3}, {26, -2}, {26, 18}, {12, 19}, {-2, 18}}, true);
  for (const auto& p : landmark_truth()) {
    if (p.kind == LandmarkKind::kPole) world.add_circle(p.position_m, 0.12);
  }
  const DrivenLoop run = drive_loop(7, 1);
  const LandmarkExtractor extractor;
  Rng rng = make_rng(8, 0);
  FastSlam slam(test_options(FastSlamAssociation::kMaximumLikelihood), run.truth.front().pose);
  SensorView view;
  std::vector<Eigen::Vector2d> estimated, odometry, actual;
  for (std::size_t k = 1; k < run.truth.size(); ++k) {
    const LaserScan scan = world.scan(run.truth[k].pose, testing::LaserSpec::lms100(), rng);
    const auto landmarks = extractor.extract(scan).landmarks;
    slam.step(run.truth[k].timestamp_s, Pose2::between(run.odometry[k - 1], run.odometry[k]),
              to_base_frame(landmarks, Pose2()), SensorView::of(scan));
  }
  const Trajectory trajectory = slam.best_trajectory();
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    estimated.push_back(trajectory[k].pose.translation());
    odometry.push_back(run.odometry[k].translation());
    actual.push_back(run.truth[k].pose.translation());
  }
  const double slam_rmse = rmse(estimated, actual);
  const double odometry_rmse = rmse(odometry, actual);
  std::cout << "scans → CSS → FastSLAM: trajectory RMSE " << slam_rmse << " m, odometry "
            << odometry_rmse << " m, " << slam.best_landmarks().size() << " landmarks\n";
  EXPECT_LT(slam_rmse * 5.0, odometry_rmse);
  EXPECT_LT(slam_rmse, 0.3);
  // 8 block corners and 8 poles are in reach of the path (two outer corners are too shallow).
  EXPECT_GE(slam.best_landmarks().size(), 14U);
  EXPECT_LE(slam.best_landmarks().size(), 20U);
}

TEST(FastSlam, LandmarkMappedTwiceIsMerged) {
  // A corner known to 1 cm, then seen 15 cm off with a 1 cm covariance: beyond the likelihood
  // gate, so the observation starts a new landmark, which lies within the merge distance.
  FastSlamOptions options;
  options.particles = 1;
  options.fastslam2 = false;
  options.association = FastSlamAssociation::kMaximumLikelihood;  // location would match it
  options.observation_noise_floor_m = 0.0;
  FastSlam slam(options);
  Landmark corner;
  corner.position_m = {5.0, 0.0};
  corner.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  for (int i = 0; i < 5; ++i) slam.step(0.1 * i, Pose2(), {corner}, SensorView{});
  corner.position_m = {5.0, 0.15};
  const FastSlamStepStats stats = slam.step(1.0, Pose2(), {corner}, SensorView{});
  EXPECT_EQ(stats.new_landmarks, 1U);
  EXPECT_EQ(stats.merged_landmarks, 1U);
  ASSERT_EQ(slam.best_landmarks().size(), 1U);
  EXPECT_EQ(slam.best_landmarks()[0].hits, 6);
  EXPECT_NEAR(slam.best_landmarks()[0].mean.y(), 0.0, 1e-9) << "the established one is kept";
  options.merge_distance_m = 0.0;
  FastSlam unmerged(options);
  corner.position_m = {5.0, 0.0};
  for (int i = 0; i < 5; ++i) unmerged.step(0.1 * i, Pose2(), {corner}, SensorView{});
  corner.position_m = {5.0, 0.15};
  unmerged.step(1.0, Pose2(), {corner}, SensorView{});
  EXPECT_EQ(unmerged.best_landmarks().size(), 2U);
}

TEST(FastSlam, OccludedLandmarksAreNotMissed) {
  // A landmark seen twice, then hidden behind a nearer hit for many scans: not removed. The
  // same landmark in plain view but unobserved is removed after misses_to_remove scans.
  FastSlamOptions options;
  options.particles = 1;
  Landmark pole;
  pole.kind = LandmarkKind::kPole;
  pole.position_m = {6.0, 0.0};
  pole.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  SensorView occluded;
  occluded.angle_min_rad = -1.0;
  occluded.angle_increment_rad = 0.01;
  occluded.ranges_m.assign(201, 18.0F);
  occluded.angle_max_rad = 1.0;
  SensorView open = occluded;
  for (int b = 95; b <= 105; ++b) occluded.ranges_m[static_cast<std::size_t>(b)] = 3.0F;
  for (const bool hidden : {true, false}) {
    FastSlam slam(options);
    slam.step(0.0, Pose2(), {pole}, open);
    slam.step(0.1, Pose2(), {pole}, open);
    for (int i = 0; i < 10; ++i) slam.step(0.2 + 0.1 * i, Pose2(), {}, hidden ? occluded : open);
    EXPECT_EQ(slam.best_landmarks().size(), hidden ? 1U : 0U) << (hidden ? "occluded" : "in view");
  }
}

TEST(FastSlamOptions, RejectsAbsurdValues) {
  FastSlamOptions options;
  options.particles = 0;
  EXPECT_THROW(FastSlam{options}, ConfigError);
  options = {};
  options.motion.alpha2_heading_per_rad = -1;
  try {
    FastSlam slam(options);
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key(), "motion.alpha2_heading_per_rad");
  }
}

}  // namespace
}  // namespace laserslam

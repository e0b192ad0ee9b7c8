#include "laserslam/slam/fastslam_motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

Moments sample_moments(const FastSlamMotionModel& model, const Pose2& start, const Pose2& delta) {
  Rng rng = make_rng(42, 0);
  const int n = 20000;
  std::vector<Eigen::Vector3d> samples;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = model.sample(start, delta, rng);
    samples.emplace_back(p.x(), p.y(), p.theta());
    m.mean += samples.back();
  }
  m.mean /= n;
  for (const auto& s : samples) m.covariance += (s - m.mean) * (s - m.mean).transpose();
  m.covariance /= n - 1;
  return m;
}

void expect_moments_match(const FastSlamMotionModel& model, const Pose2& start,
                          const Pose2& delta) {
  const Moments m = sample_moments(model, start, delta);
  const Pose2 predicted = model.predict(start, delta);
  const Eigen::Matrix3d covariance = model.covariance(start, delta);
  EXPECT_NEAR(m.mean.x(), predicted.x(), 3e-3);
  EXPECT_NEAR(m.mean.y(), predicted.y(), 3e-3);
  EXPECT_NEAR(m.mean.z(), predicted.theta(), 3e-3);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(m.covariance(r, c), covariance(r, c),
                  0.1 * std::sqrt(covariance(r, r) * covariance(c, c)) + 1e-9)
          << r << "," << c;
    }
  }
}

TEST(FastSlamMotionModel, DistanceHeadingNoiseGrowsWithTheMotion) {
  const FastSlamMotionModel model;  // α1 = α2 = 0.05, 0.02 rad/m
  const Pose2 start(1.0, 2.0, 0.3);
  expect_moments_match(model, start, Pose2(0.5, 0.05, 0.2));
  const Moments short_step = sample_moments(model, Pose2(), Pose2(0.1, 0, 0));
  const Moments long_step = sample_moments(model, Pose2(), Pose2(1.0, 0, 0));
  // σ_d = α1·d and σ_θ = 0.02 rad/m · d: ten times the distance, ten times both spreads.
  EXPECT_NEAR(std::sqrt(long_step.covariance(0, 0) / short_step.covariance(0, 0)), 10.0, 0.5);
  EXPECT_NEAR(std::sqrt(long_step.covariance(2, 2) / short_step.covariance(2, 2)), 10.0, 0.5);
  EXPECT_NEAR(std::sqrt(long_step.covariance(0, 0)), 0.05, 0.003);
}

TEST(FastSlamMotionModel, PaperModelWithoutExtraTermHasNoHeadingNoiseOnStraightRuns) {
  FastSlamMotionOptions options;
  options.heading_noise_per_m = 0.0;  // exactly the paper's α1, α2
  const FastSlamMotionModel model(options);
  const Moments m = sample_moments(model, Pose2(), Pose2(1.0, 0.0, 0.0));
  EXPECT_NEAR(m.covariance(2, 2), 0.0, 1e-20);
  EXPECT_NEAR(std::sqrt(m.covariance(0, 0)), 0.05, 0.003);  // α1 · 1 m
}

TEST(FastSlamMotionModel, OdometryModelMatchesItsLinearisation) {
  FastSlamMotionOptions options;
  options.model = FastSlamMotionModelKind::kOdometry;
  const FastSlamMotionModel model(options);
  expect_moments_match(model, Pose2(-3.0, 0.5, -2.0), Pose2(0.4, 0.1, -0.3));
}

TEST(FastSlamMotionModel, NoMotionNoNoiseAndReversingIsNotAHalfTurn) {
  for (const auto kind :
       {FastSlamMotionModelKind::kDistanceHeading, FastSlamMotionModelKind::kOdometry}) {
    FastSlamMotionOptions options;
    options.model = kind;
    const FastSlamMotionModel model(options);
    Rng rng = make_rng(1, 0);
    EXPECT_TRUE(model.sample(Pose2(1, 2, 3), Pose2(), rng).is_approx(Pose2(1, 2, 3)));
    const Pose2 back = model.predict(Pose2(0, 0, 0), Pose2(-0.5, 0.0, 0.0));
    EXPECT_TRUE(back.is_approx(Pose2(-0.5, 0.0, 0.0), 1e-9)) << back;
  }
}

TEST(FastSlamMotionOptions, RejectsNegativeNoise) {
  FastSlamMotionOptions options;
  options.alpha1_distance_per_m = -0.1;
  EXPECT_THROW(FastSlamMotionModel{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam

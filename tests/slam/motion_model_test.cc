#include "laserslam/slam/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

TEST(MotionModel, NoiseGrowsWithTheFourGMappingTerms) {
  MotionModelOptions options;
  options.translation_per_translation = 0.1;         // srr
  options.translation_per_rotation_m_per_rad = 0.2;  // str (as GMapping's code uses it)
  options.rotation_per_translation_rad_per_m = 0.3;  // srt
  options.rotation_per_rotation = 0.4;               // stt
  options.lateral_fraction = 0.5;
  const MotionModel model(options);
  // 1 m forward: forward 0.1, sideways 0.5 · 0.1, rotation 0.3.
  const Eigen::Vector3d forward = model.sigmas(Pose2(1.0, 0.0, 0.0));
  EXPECT_NEAR(forward.x(), 0.1, 1e-12);
  EXPECT_NEAR(forward.y(), 0.05, 1e-12);
  EXPECT_NEAR(forward.z(), 0.3, 1e-12);
  // A turn on the spot of 0.5 rad: translation 0.2 · 0.5 on both axes, rotation 0.4 · 0.5.
  const Eigen::Vector3d turn = model.sigmas(Pose2(0.0, 0.0, 0.5));
  EXPECT_NEAR(turn.x(), 0.1, 1e-12);
  EXPECT_NEAR(turn.y(), 0.1, 1e-12);
  EXPECT_NEAR(turn.z(), 0.2, 1e-12);
  // Standing still is not certain.
  const Eigen::Vector3d still = model.sigmas(Pose2());
  EXPECT_DOUBLE_EQ(still.x(), options.min_translation_sigma_m);
  EXPECT_DOUBLE_EQ(still.z(), options.min_rotation_sigma_rad);
}

TEST(MotionModel, PredictionRotatesTheNoiseIntoTheMapFrame) {
  const MotionModel model;
  const Pose2 start(2.0, 1.0, M_PI / 2);  // facing +y
  const PoseGaussian prior = model.predict(start, Pose2(1.0, 0.0, 0.0));
  EXPECT_TRUE(prior.mean.is_approx(Pose2(2.0, 2.0, M_PI / 2), 1e-12));
  // Forward (larger) noise now lies along the map's y axis.
  EXPECT_GT(prior.covariance(1, 1), prior.covariance(0, 0));
  EXPECT_NEAR(std::sqrt(prior.covariance(1, 1)), model.sigmas(Pose2(1.0, 0.0, 0.0)).x(), 1e-12);
}

TEST(MotionModel, SamplesHaveThePredictedSpread) {
  const MotionModel model;
  Rng rng = make_rng(5, 0);
  const Pose2 start(0.0, 0.0, 0.0);
  const Pose2 delta(0.5, 0.0, 0.2);
  const PoseGaussian prior = model.predict(start, delta);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 draw = model.sample(start, delta, rng);
    const Eigen::Vector3d d(draw.x() - prior.mean.x(), draw.y() - prior.mean.y(),
                            draw.theta() - prior.mean.theta());
    sum += d;
    sum_squares += d.cwiseAbs2();
  }
  const Eigen::Vector3d variance = sum_squares / n - (sum / n).cwiseAbs2();
  // Sampling adds the noise to the motion before composing; for small noise the spread matches.
  EXPECT_NEAR(std::sqrt(variance.z()), std::sqrt(prior.covariance(2, 2)),
              0.03 * std::sqrt(prior.covariance(2, 2)));
  EXPECT_NEAR(std::sqrt(variance.x()), std::sqrt(prior.covariance(0, 0)),
              0.1 * std::sqrt(prior.covariance(0, 0)));
}

TEST(MotionModel, RejectsNegativeNoise) {
  MotionModelOptions options;
  options.rotation_per_rotation = -0.1;
  EXPECT_THROW(MotionModel{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam

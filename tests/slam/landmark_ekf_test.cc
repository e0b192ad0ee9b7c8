#include "laserslam/slam/landmark_ekf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/landmark_fixtures.h"

namespace laserslam {
namespace {

TEST(ObservationModel, PredictsInTheBaseFrameWithExactJacobians) {
  const Pose2 pose(1.0, 2.0, 0.7);
  const Eigen::Vector2d landmark(4.0, -1.0);
  EXPECT_TRUE((pose * predict_observation(pose, landmark)).isApprox(landmark, 1e-12));
  const double h = 1e-6;
  const auto jacobian = observation_pose_jacobian(pose, landmark);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(k) = h;
    const Pose2 plus(pose.x() + d.x(), pose.y() + d.y(), pose.theta() + d.z());
    const Pose2 minus(pose.x() - d.x(), pose.y() - d.y(), pose.theta() - d.z());
    const Eigen::Vector2d numeric =
        (predict_observation(plus, landmark) - predict_observation(minus, landmark)) / (2 * h);
    EXPECT_TRUE(numeric.isApprox(jacobian.col(k), 1e-6)) << k;
  }
  const Eigen::Matrix2d h_m = observation_landmark_jacobian(pose);
  EXPECT_TRUE(h_m.isApprox(pose.rotation().transpose()));
}

TEST(GaussianLogLikelihood, MatchesTheDensity) {
  const Eigen::Matrix2d covariance = Eigen::Vector2d(0.04, 0.01).asDiagonal();
  const double expected = std::log(std::exp(-0.5 * (0.1 * 0.1 / 0.04 + 0.05 * 0.05 / 0.01)) /
                                   (2.0 * M_PI * std::sqrt(0.04 * 0.01)));
  EXPECT_NEAR(gaussian_log_likelihood({0.1, 0.05}, covariance), expected, 1e-12);
}

TEST(LandmarkEkf, InitializesInTheMapFrame) {
  const Pose2 pose(1.0, 2.0, M_PI / 2);
  Landmark seen = testing::observation({3.0, 0.0}, 0.1);
  seen.covariance(0, 0) = 0.04;  // 0.2 m along the beam, 0.1 m across
  seen.kind = LandmarkKind::kPole;
  const LandmarkEstimate landmark = initialize_landmark(pose, seen);
  EXPECT_TRUE(landmark.mean.isApprox(Eigen::Vector2d(1.0, 5.0), 1e-12));
  // Turned by 90°: the long axis now lies along the map's y.
  EXPECT_NEAR(landmark.covariance(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(landmark.covariance(1, 1), 0.04, 1e-12);
  EXPECT_EQ(landmark.kind, LandmarkKind::kPole);
  EXPECT_EQ(landmark.hits, 1);
}

TEST(LandmarkEkf, EqualUncertaintiesMeetHalfWay) {
  // Prior N((5, 0), 0.01 I), observation of (5.2, 0) with 0.01 I from the origin: the Kalman
  // gain is 1/2, so the mean moves half way and the variance halves.
  LandmarkEstimate prior;
  prior.mean = {5.0, 0.0};
  prior.covariance = Eigen::Matrix2d::Identity() * 0.01;
  prior.hits = 4;
  const LandmarkEstimate posterior =
      update_landmark(prior, Pose2(), testing::observation({5.2, 0.0}, 0.1));
  EXPECT_TRUE(posterior.mean.isApprox(Eigen::Vector2d(5.1, 0.0), 1e-12));
  EXPECT_TRUE(posterior.covariance.isApprox(Eigen::Matrix2d::Identity() * 0.005, 1e-12));
  EXPECT_EQ(posterior.hits, 4) << "counts are the caller's";
}

TEST(LandmarkEkf, PreciseObservationDominatesFromARotatedPose) {
  LandmarkEstimate prior;
  prior.mean = {0.0, 3.0};
  prior.covariance = Eigen::Matrix2d::Identity();
  // Seen from (0, 0, 90°) at 3.5 m straight ahead, i.e. at (0, 3.5) in the map, 1 cm sigma.
  const LandmarkEstimate posterior =
      update_landmark(prior, Pose2(0.0, 0.0, M_PI / 2), testing::observation({3.5, 0.0}, 0.01));
  EXPECT_NEAR(posterior.mean.x(), 0.0, 1e-9);
  EXPECT_NEAR(posterior.mean.y(), 3.5, 1e-3);
  EXPECT_LT(posterior.covariance.trace(), 2.1e-4);
  EXPECT_NEAR(posterior.covariance(0, 1), posterior.covariance(1, 0), 1e-15);
}

TEST(LandmarkEkf, NewLandmarkLikelihoodIsTheDensityAtTheGate) {
  const Landmark seen = testing::observation({1.0, 1.0}, 0.1);
  // At Mahalanobis distance 3 along x: innovation (0.3, 0) under 0.01 I.
  EXPECT_NEAR(new_landmark_log_likelihood(seen, 3.0),
              gaussian_log_likelihood({0.3, 0.0}, seen.covariance), 1e-12);
  EXPECT_GT(new_landmark_log_likelihood(seen, 2.0), new_landmark_log_likelihood(seen, 3.0));
}

}  // namespace
}  // namespace laserslam

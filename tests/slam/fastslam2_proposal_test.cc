#include "laserslam/slam/fastslam2_proposal.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "support/landmark_fixtures.h"

namespace laserslam {
namespace {

TEST(LandmarkPoseProposal, PreciseLandmarksPullThePoseToTheTruth) {
  // Truth (1.0, 0.5, 0.1); odometry predicts (1.2, 0.4, 0.05) with a loose prior.
  const Pose2 truth(1.0, 0.5, 0.1);
  const Pose2 predicted(1.2, 0.4, 0.05);
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.1 * 0.1).asDiagonal();
  const std::vector<LandmarkEstimate> landmarks = {testing::estimate({6.0, 0.0}, 0.01),
                                                   testing::estimate({4.0, 4.0}, 0.01),
                                                   testing::estimate({0.0, -4.0}, 0.01)};
  std::vector<Landmark> seen;
  for (const auto& landmark : landmarks) {
    seen.push_back(testing::observation(predict_observation(truth, landmark.mean), 0.01));
  }
  std::vector<MatchedObservation> matched;
  for (std::size_t i = 0; i < seen.size(); ++i) matched.push_back({&seen[i], &landmarks[i]});
  const LandmarkPoseProposal proposal = landmark_pose_proposal(predicted, prior, matched);
  EXPECT_NEAR(proposal.mean.x(), truth.x(), 0.01);
  EXPECT_NEAR(proposal.mean.y(), truth.y(), 0.01);
  EXPECT_NEAR(proposal.mean.z(), truth.theta(), 0.003);
  // Far tighter than the prior, and a valid covariance.
  EXPECT_LT(proposal.covariance.trace(), 0.01 * prior.trace());
  EXPECT_GT(proposal.covariance.determinant(), 0.0);
  EXPECT_TRUE(proposal.covariance.isApprox(proposal.covariance.transpose()));
}

TEST(LandmarkPoseProposal, WeightIsHigherWhenThePredictionExplainsTheObservations) {
  const Pose2 truth(0.0, 0.0, 0.0);
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal();
  const LandmarkEstimate landmark = testing::estimate({5.0, 1.0}, 0.02);
  const Landmark seen = testing::observation(predict_observation(truth, landmark.mean), 0.02);
  const std::vector<MatchedObservation> matched = {{&seen, &landmark}};
  const double good = landmark_pose_proposal(truth, prior, matched).log_weight;
  const double poor = landmark_pose_proposal(Pose2(0.3, -0.2, 0.05), prior, matched).log_weight;
  EXPECT_GT(good, poor + 5.0);
}

TEST(LandmarkPoseProposal, AnExactPredictionStaysPut) {
  const Pose2 predicted(2.0, -1.0, 0.4);
  const Eigen::Matrix3d prior = Eigen::Matrix3d::Identity() * 0.01;
  const LandmarkEstimate landmark = testing::estimate({5.0, 1.0}, 0.05);
  const Landmark seen = testing::observation(predict_observation(predicted, landmark.mean), 0.05);
  const LandmarkPoseProposal proposal =
      landmark_pose_proposal(predicted, prior, {{&seen, &landmark}});
  EXPECT_TRUE(proposal.mean.isApprox(Eigen::Vector3d(2.0, -1.0, 0.4), 1e-9));
  // One point landmark constrains two of three directions: the covariance shrinks but stays
  // positive definite.
  EXPECT_LT(proposal.covariance.determinant(), prior.determinant());
  EXPECT_GT(proposal.covariance.determinant(), 0.0);
}

}  // namespace
}  // namespace laserslam

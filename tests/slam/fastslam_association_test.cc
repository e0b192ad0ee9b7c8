#include "laserslam/slam/fastslam_association.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/landmark_fixtures.h"

namespace laserslam {
namespace {

TEST(AssociateObservations, NearestWithinGateOrNew) {
  PersistentArray<LandmarkEstimate> map;
  map.push_back(testing::estimate({5.0, 0.0}, 0.05));
  map.push_back(testing::estimate({5.0, 2.0}, 0.05));
  const Pose2 pose(0.0, 0.0, 0.0);
  for (const auto method :
       {FastSlamAssociation::kLocation, FastSlamAssociation::kMaximumLikelihood}) {
    AssociationSettings settings;
    settings.method = method;
    const auto matches = associate_observations(
        pose, Eigen::Matrix3d::Zero(),
        {testing::observation({5.05, 0.02}, 0.02), testing::observation({4.98, 1.95}, 0.02),
         testing::observation({9.0, 9.0}, 0.02)},
        map, settings);
    ASSERT_EQ(matches.size(), 3U);
    EXPECT_EQ(matches[0], std::optional<std::size_t>(0));
    EXPECT_EQ(matches[1], std::optional<std::size_t>(1));
    EXPECT_FALSE(matches[2].has_value()) << "far from every landmark: a new one";
  }
}

TEST(AssociateObservations, OneToOneAndKindsNeverMix) {
  PersistentArray<LandmarkEstimate> map;
  map.push_back(testing::estimate({5.0, 0.0}, 0.05));
  map.push_back(testing::estimate({6.0, 0.0}, 0.05, LandmarkKind::kPole));
  AssociationSettings settings;
  settings.method = FastSlamAssociation::kLocation;
  Landmark pole = testing::observation({5.0, 0.05}, 0.02);
  pole.kind = LandmarkKind::kPole;
  // Two corner observations near the one corner: the nearer gets it, the other is new. The pole
  // observation is nearer to the corner than to the pole but only a pole can take it.
  const auto matches = associate_observations(
      Pose2(), Eigen::Matrix3d::Zero(),
      {testing::observation({5.2, 0.0}, 0.02), testing::observation({5.03, 0.0}, 0.02), pole}, map,
      settings);
  EXPECT_FALSE(matches[0].has_value());
  EXPECT_EQ(matches[1], std::optional<std::size_t>(0));
  EXPECT_FALSE(matches[2].has_value()) << "pole at 1 m from the only pole: beyond the 0.6 m gate";
}

TEST(AssociateObservations, MaximumLikelihoodUsesTheUncertaintyLocationDoesNot) {
  // Landmark A is well known, B is uncertain along y. An observation 0.25 m from A and 0.35 m
  // from B along B's uncertain axis: location picks A, the likelihood picks B.
  PersistentArray<LandmarkEstimate> map;
  map.push_back(testing::estimate({5.0, 0.0}, 0.02));
  LandmarkEstimate b = testing::estimate({5.0, 0.6}, 0.05);
  b.covariance << 0.02 * 0.02, 0.0, 0.0, 0.3 * 0.3;
  map.push_back(b);
  const std::vector<Landmark> observations = {testing::observation({5.0, 0.25}, 0.02)};
  AssociationSettings location;
  location.method = FastSlamAssociation::kLocation;
  AssociationSettings likelihood;
  EXPECT_EQ(
      associate_observations(Pose2(), Eigen::Matrix3d::Zero(), observations, map, location)[0],
      std::optional<std::size_t>(0));
  EXPECT_EQ(
      associate_observations(Pose2(), Eigen::Matrix3d::Zero(), observations, map, likelihood)[0],
      std::optional<std::size_t>(1));
}

TEST(AssociateObservations, PoseUncertaintyWidensTheLikelihoodGate) {
  PersistentArray<LandmarkEstimate> map;
  map.push_back(testing::estimate({5.0, 0.0}, 0.02));
  const std::vector<Landmark> observations = {testing::observation({5.0, 0.4}, 0.02)};
  const AssociationSettings settings;
  EXPECT_FALSE(
      associate_observations(Pose2(), Eigen::Matrix3d::Zero(), observations, map, settings)[0]);
  Eigen::Matrix3d pose_covariance = Eigen::Matrix3d::Zero();
  pose_covariance(2, 2) = 0.05 * 0.05;  // 3° of heading doubt is 0.25 m at 5 m
  EXPECT_TRUE(associate_observations(Pose2(), pose_covariance, observations, map, settings)[0]);
}

}  // namespace
}  // namespace laserslam

// The shared Gauss-Newton refinement and the match information, on residuals whose optimum is
// known by hand: a quadratic bowl, the same with a Gaussian prior, a corridor without
// information along one axis, a trust region.
#include "laserslam/matching/pose_refinement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/matching/match_information.h"

namespace laserslam {
namespace {

// Cost 0.5 (x - target)ᵀ A (x - target): Gauss-Newton is exact on it.
struct Bowl {
  Eigen::Matrix3d a;
  Eigen::Vector3d target;
  PoseLinearization at(const Eigen::Vector3d& x) const {
    PoseLinearization lin;
    lin.hessian = a;
    lin.gradient = a * (x - target);
    lin.cost = 0.5 * (x - target).dot(a * (x - target));
    return lin;
  }
  double cost(const Eigen::Vector3d& x) const { return at(x).cost; }
};

RefinedPose refine(const Bowl& bowl, const Eigen::Vector3d& start,
                   const PoseRefinementOptions& options) {
  return refine_pose([&](const Eigen::Vector3d& x) { return bowl.at(x); },
                     [&](const Eigen::Vector3d& x) { return bowl.cost(x); }, start, 1.0, options);
}

TEST(PoseRefinement, ReachesTheMinimumOfAQuadraticInOneStep) {
  Eigen::Matrix3d a;
  a << 200, 30, 5, 30, 100, -8, 5, -8, 50;
  const Bowl bowl{a, {0.3, -0.2, 0.05}};
  const RefinedPose refined = refine(bowl, Eigen::Vector3d::Zero(), {});
  EXPECT_LT((refined.pose - bowl.target).norm(), 1e-12);
  EXPECT_LE(refined.iterations, 2);
}

TEST(PoseRefinement, APriorPullsToTheInformationWeightedMean) {
  // Data information 100 per axis at (0.2, 0.2, 0.02); prior σ 0.1 m, 0.1 rad (information 100)
  // at the origin: the optimum is halfway.
  const Bowl bowl{100.0 * Eigen::Matrix3d::Identity(), {0.2, 0.2, 0.02}};
  PoseRefinementOptions options;
  options.prior = PosePrior{Pose2(), 0.1, 0.1};
  const RefinedPose refined = refine(bowl, bowl.target, options);
  EXPECT_LT((refined.pose - Eigen::Vector3d(0.1, 0.1, 0.01)).norm(), 1e-9) << refined.pose;
}

TEST(PoseRefinement, LeavesADirectionWithoutInformationWhereItStarted) {
  // A corridor along y: the walls fix x and the heading, nothing fixes y.
  const Bowl bowl{Eigen::Vector3d(1000.0, 0.0, 1000.0).asDiagonal(), {0.1, 5.0, 0.02}};
  const RefinedPose refined = refine(bowl, {0.0, 0.7, 0.0}, {});
  EXPECT_NEAR(refined.pose.x(), 0.1, 1e-9);
  EXPECT_EQ(refined.pose.y(), 0.7);
  EXPECT_NEAR(refined.pose.z(), 0.02, 1e-9);
}

TEST(PoseRefinement, StaysInsideItsTrustRegion) {
  const Bowl bowl{100.0 * Eigen::Matrix3d::Identity(), {0.5, 0.0, 0.1}};
  PoseRefinementOptions options;
  options.line_search = false;
  options.trust_region = TrustRegion{Eigen::Vector3d::Zero(), 0.06, 0.015};
  const RefinedPose refined = refine(bowl, Eigen::Vector3d::Zero(), options);
  EXPECT_NEAR(refined.pose.head<2>().norm(), 0.06, 1e-12);
  EXPECT_NEAR(refined.pose.z(), 0.015, 1e-12);
}

TEST(MatchInformation, ACorridorHasOneDegenerateDirectionAndHugeVarianceAlongIt) {
  const Eigen::Matrix3d corridor = Eigen::Vector3d(1e4, 1e-3, 4e4).asDiagonal();
  const MatchInformation info = match_information(corridor, 2.0, 0.01);
  EXPECT_EQ(info.degenerate_directions, 1);
  EXPECT_NEAR(info.constrained_information(1, 1), 0.0, 1e-9);
  EXPECT_NEAR(info.constrained_information(0, 0), 1e4, 1e-6);
  EXPECT_NEAR(info.covariance(0, 0), 1e-4, 1e-12);
  EXPECT_GT(info.covariance(1, 1), 100.0);
}

TEST(MatchInformation, MotionAlongADegenerateDirectionIsTakenBack) {
  const Eigen::Matrix3d corridor = Eigen::Vector3d(1e4, 1e-3, 1e4).asDiagonal();
  const auto back =
      without_degenerate_motion(Eigen::Vector3d::Zero(), {0.02, 0.4, 0.01}, corridor, 1.0, 0.01);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - Eigen::Vector3d(0.02, 0.0, 0.01)).norm(), 1e-12);
  EXPECT_FALSE(without_degenerate_motion(Eigen::Vector3d::Zero(), {0.02, 0.4, 0.01},
                                         Eigen::Matrix3d::Identity(), 1.0, 0.01));
}

}  // namespace
}  // namespace laserslam

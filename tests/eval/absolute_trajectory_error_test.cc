// Absolute trajectory error after least-squares SE(2) alignment (Horn/Umeyama, planar).
#include "laserslam/eval/absolute_trajectory_error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"
#include "laserslam/eval/rigid_alignment.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

Trajectory wiggly_reference(std::size_t count) {
  Trajectory reference;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    reference.push_back({100.0 + t, Pose2(3.0 * std::cos(t), 2.0 * std::sin(2.0 * t), 0.3 * t)});
  }
  return reference;
}

Trajectory moved(const Trajectory& trajectory, const Pose2& motion) {
  Trajectory result;
  for (const auto& stamped : trajectory)
    result.push_back({stamped.timestamp_s, motion * stamped.pose});
  return result;
}

TEST(RigidAlignment, RecoversAKnownRigidTransform) {
  const Trajectory reference = wiggly_reference(50);
  const Pose2 truth(4.0, -7.5, 2.5);
  std::vector<Eigen::Vector2d> estimate;
  std::vector<Eigen::Vector2d> target;
  for (const auto& stamped : reference) {
    estimate.push_back(truth.inverse() * stamped.pose.translation());
    target.push_back(stamped.pose.translation());
  }
  const auto alignment = align_rigid_2d(estimate, target);
  ASSERT_TRUE(alignment);
  EXPECT_TRUE(alignment->is_approx(truth, 1e-10)) << *alignment;
}

TEST(RigidAlignment, IsTheLeastSquaresSolutionUnderNoise) {
  // Against Eigen's SVD-based Umeyama (no scaling) on noisy points.
  Rng rng = make_rng(7, 0);
  std::vector<Eigen::Vector2d> estimate;
  std::vector<Eigen::Vector2d> target;
  const Pose2 truth(-1.0, 2.0, -0.7);
  for (const auto& stamped : wiggly_reference(80)) {
    estimate.push_back(stamped.pose.translation());
    target.push_back(truth * stamped.pose.translation() +
                     Eigen::Vector2d(0.2 * standard_normal(rng), 0.2 * standard_normal(rng)));
  }
  Eigen::MatrixXd source(2, estimate.size());
  Eigen::MatrixXd destination(2, estimate.size());
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    source.col(static_cast<Eigen::Index>(i)) = estimate[i];
    destination.col(static_cast<Eigen::Index>(i)) = target[i];
  }
  const Eigen::MatrixXd umeyama = Eigen::umeyama(source, destination, false);
  const auto alignment = align_rigid_2d(estimate, target);
  ASSERT_TRUE(alignment);
  EXPECT_TRUE(alignment->matrix().isApprox(umeyama, 1e-9)) << alignment->matrix() << "\n"
                                                           << umeyama;
}

TEST(RigidAlignment, NeedsTwoPointsOfEachSet) {
  EXPECT_FALSE(align_rigid_2d({Eigen::Vector2d(1, 1)}, {Eigen::Vector2d(0, 0)}));
  EXPECT_FALSE(
      align_rigid_2d({Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 1)}, {Eigen::Vector2d(0, 0)}));
}

TEST(AbsoluteTrajectoryError, ZeroForARigidlyMovedCopy) {
  const Trajectory reference = wiggly_reference(40);
  const Pose2 offset(10.0, 20.0, -1.2);
  const auto report = evaluate_absolute_trajectory_error(PoseIndex(moved(reference, offset)),
                                                         reference, {}, "est", "ref");
  EXPECT_EQ(report.errors.size(), 40U);
  EXPECT_EQ(report.unmatched, 0U);
  EXPECT_TRUE(report.alignment.is_approx(offset.inverse(), 1e-9)) << report.alignment;
  EXPECT_LT(report.translation_m.max, 1e-9);
  EXPECT_LT(report.rotation_deg.max, 1e-9);
  const Metrics metrics = report.metrics();
  EXPECT_LT(metrics.number("ate_rmse_m"), 1e-9);
  EXPECT_NEAR(metrics.number("ate_alignment_theta_deg"), rad_to_deg(1.2), 1e-7);
}

TEST(AbsoluteTrajectoryError, HandComputedErrorOfAScaledSquare) {
  // The estimate is the unit square grown by 10% about its centre, then moved: the best rigid
  // fit leaves every corner 0.1 · √0.5 m off, whatever the motion.
  const Trajectory reference = {
      {1, Pose2(0, 0, 0)}, {2, Pose2(1, 0, 0)}, {3, Pose2(1, 1, 0)}, {4, Pose2(0, 1, 0)}};
  Trajectory estimate;
  const Pose2 motion(-3.0, 5.0, 0.9);
  for (const auto& stamped : reference) {
    const Eigen::Vector2d grown =
        Eigen::Vector2d(0.5, 0.5) + 1.1 * (stamped.pose.translation() - Eigen::Vector2d(0.5, 0.5));
    estimate.push_back({stamped.timestamp_s, motion * Pose2(grown, 0.05)});
  }
  const auto report =
      evaluate_absolute_trajectory_error(PoseIndex(estimate), reference, {}, "e", "r");
  const double expected = 0.1 * std::sqrt(0.5);
  EXPECT_NEAR(report.translation_m.rmse, expected, 1e-12);
  EXPECT_NEAR(report.translation_m.mean, expected, 1e-12);
  EXPECT_NEAR(report.translation_m.median, expected, 1e-12);
  EXPECT_NEAR(report.translation_m.max, expected, 1e-12);
  EXPECT_NEAR(report.rotation_deg.max, rad_to_deg(0.05), 1e-9);
}

TEST(AbsoluteTrajectoryError, MatchesByTimestampAndCountsUnmatchedPoses) {
  const Trajectory reference = wiggly_reference(30);
  Trajectory estimate;
  for (std::size_t i = 0; i < reference.size(); i += 3) estimate.push_back(reference[i]);
  const auto report =
      evaluate_absolute_trajectory_error(PoseIndex(estimate), reference, {}, "e", "r");
  EXPECT_EQ(report.errors.size(), 10U);
  EXPECT_EQ(report.unmatched, 20U);
  EXPECT_LT(report.translation_m.max, 1e-9);

  AbsoluteTrajectoryErrorOptions strict;
  strict.require_all = true;
  try {
    evaluate_absolute_trajectory_error(PoseIndex(estimate), reference, strict, "est.tum",
                                       "ref.tum");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "ref.tum: timestamp: reference pose at 100.100000 s has no pose in "
                 "est.tum");
  }
}

TEST(AbsoluteTrajectoryError, TooFewMatchesIsAnError) {
  const Trajectory reference = wiggly_reference(5);
  Trajectory estimate = {{50.0, Pose2()}, reference[2]};
  try {
    evaluate_absolute_trajectory_error(PoseIndex(estimate), reference, {}, "est.tum", "ref.tum");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "ref.tum: 1 of its 5 poses have a pose in est.tum; at least 2 are "
                 "needed");
  }
}

}  // namespace
}  // namespace laserslam

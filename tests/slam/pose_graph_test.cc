#include "laserslam/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/random.h"

namespace laserslam {
namespace {

Eigen::Matrix3d information(double sigma_xy, double sigma_theta) {
  return Eigen::Vector3d(1.0 / (sigma_xy * sigma_xy), 1.0 / (sigma_xy * sigma_xy),
                         1.0 / (sigma_theta * sigma_theta))
      .asDiagonal();
}

TEST(PoseGraph, ClosesASquareLoop) {
  // A square driven with biased odometry (every turn 5% too short) plus one loop-closing
  // measurement: the optimum spreads the error and returns to the start.
  PoseGraph graph;
  const Pose2 side(2.0, 0.0, M_PI / 2 * 0.95);
  Pose2 pose;
  graph.add_node(pose);
  for (int i = 0; i < 4; ++i) {
    pose = pose * side;
    graph.add_node(pose);
    graph.add_relative(static_cast<std::size_t>(i), static_cast<std::size_t>(i + 1), side,
                       information(0.05, 0.05));
  }
  graph.add_absolute(0, Pose2(), information(0.001, 0.001));
  graph.add_relative(0, 4, Pose2(), information(0.01, 0.01));  // back where it started
  EXPECT_GT(graph.poses()[4].translation().norm(), 0.3) << "odometry alone does not close";
  const double before = graph.chi_squared();
  graph.optimize(20);
  EXPECT_LT(graph.chi_squared(), 0.01 * before);
  EXPECT_LT(graph.poses()[4].translation().norm(), 0.05);
  EXPECT_NEAR(std::abs(graph.poses()[2].x()), 2.0, 0.15) << "the square keeps its size";
}

TEST(PoseGraph, WeighsConstraintsByTheirInformation) {
  // One pose seen by two absolute measurements 10 cm apart, one four times as confident.
  PoseGraph graph;
  graph.add_node(Pose2(5.0, 5.0, 1.0));
  graph.add_absolute(0, Pose2(0.0, 0.0, 0.0), information(0.01, 0.01));
  graph.add_absolute(0, Pose2(0.1, 0.0, 0.0), information(0.02, 0.02));
  graph.optimize(10);
  EXPECT_NEAR(graph.poses()[0].x(), 0.02, 1e-6) << "(4 · 0 + 1 · 0.1) / 5";
  EXPECT_NEAR(graph.poses()[0].theta(), 0.0, 1e-6);
}

TEST(PoseGraph, SolvesAChainAgainstHandComputedPoses) {
  // Node 0 fixed at the origin; node 1 measured 1 m ahead from node 0 (σ 0.1) and, absolutely,
  // at x = 1.3 (σ 0.2): the weighted mean along x is (1/0.01 · 1 + 1/0.04 · 1.3) / (125) = 1.06.
  // Node 2 is only tied to node 1 (turned 90°, 1 m ahead), so it follows: (1.06, 1, π/2).
  PoseGraph graph;
  graph.add_node(Pose2());
  graph.add_node(Pose2(0.5, 0.2, 0.1));
  graph.add_node(Pose2(0.0, 0.0, 0.0));
  graph.set_fixed(0);
  graph.add_relative(0, 1, Pose2(1.0, 0.0, 0.0), information(0.1, 0.01));
  graph.add_absolute(1, Pose2(1.3, 0.0, 0.0), information(0.2, 0.02));
  graph.add_relative(1, 2, Pose2(0.0, 1.0, M_PI / 2), information(0.1, 0.01));
  const PoseGraphSolveSummary summary = graph.solve();
  EXPECT_LT(summary.cost_after, summary.cost_before);
  EXPECT_TRUE(graph.poses()[0].is_approx(Pose2()));
  EXPECT_NEAR(graph.poses()[1].x(), 1.06, 1e-6);
  EXPECT_NEAR(graph.poses()[1].y(), 0.0, 1e-6);
  EXPECT_NEAR(graph.poses()[1].theta(), 0.0, 1e-6);
  EXPECT_NEAR(graph.poses()[2].x(), 1.06, 1e-6);
  EXPECT_NEAR(graph.poses()[2].y(), 1.0, 1e-6);
  EXPECT_NEAR(graph.poses()[2].theta(), M_PI / 2, 1e-6);
}

// A square of four 2 m sides driven with exact odometry, closed by a right loop closure and by
// a wrong one that says the robot is 1.5 m off where it ended.
struct SquareWithFalseClosure {
  PoseGraph graph;
  std::size_t false_closure = 0;
  explicit SquareWithFalseClosure(const RobustKernel& kernel) {
    const Pose2 side(2.0, 0.0, M_PI / 2);
    Pose2 pose;
    graph.add_node(pose);
    graph.set_fixed(0);
    for (std::size_t i = 0; i < 4; ++i) {
      pose = pose * side;
      graph.add_node(pose);
      graph.add_relative(i, i + 1, side, information(0.02, 0.01));
    }
    graph.add_relative(0, 4, Pose2(), information(0.05, 0.02), kernel);
    false_closure = graph.add_relative(0, 4, Pose2(1.5, 0.0, 0.0), information(0.05, 0.02), kernel);
  }
};

TEST(PoseGraph, ARobustLossKeepsAFalseLoopClosureFromBendingTheMap) {
  for (const RobustLoss loss : {RobustLoss::kCauchy, RobustLoss::kDcs}) {
    SquareWithFalseClosure robust({loss, 1.0});
    robust.graph.solve();
    EXPECT_LT(robust.graph.poses()[4].translation().norm(), 0.02) << static_cast<int>(loss);
    EXPECT_LT(robust.graph.constraint_weight(robust.false_closure), 0.01);
    EXPECT_NEAR(robust.graph.poses()[2].x(), 2.0, 0.01) << "the square keeps its shape";
  }
  SquareWithFalseClosure plain({RobustLoss::kNone, 1.0});
  plain.graph.solve();
  EXPECT_GT(plain.graph.poses()[4].translation().norm(), 0.3)
      << "without it, the wrong closure drags the end half way";
}

TEST(PoseGraph, RobustKernelsAreQuadraticForSmallErrors) {
  for (const RobustLoss loss :
       {RobustLoss::kHuber, RobustLoss::kCauchy, RobustLoss::kDcs, RobustLoss::kNone}) {
    const RobustKernel kernel{loss, 2.0};
    EXPECT_NEAR(kernel.cost(0.01), 0.01, 1e-4);
    EXPECT_NEAR(kernel.weight(0.01), 1.0, 1e-2);
    if (loss != RobustLoss::kNone) {
      EXPECT_LT(kernel.cost(400.0), 400.0 / 4.0) << "large errors count far less";
      EXPECT_LT(kernel.weight(400.0), 0.15);
    }
  }
}

}  // namespace
}  // namespace laserslam

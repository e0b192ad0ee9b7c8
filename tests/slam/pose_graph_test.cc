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

}  // namespace
}  // namespace laserslam

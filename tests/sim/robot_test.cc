// The differential-drive platform: limits, scripted routes, and the closed loop with collisions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/sim/collision.h"
#include "laserslam/sim/differential_drive.h"
#include "laserslam/sim/robot_simulation.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DifferentialDrive, FollowsCommandsWithinItsLimits) {
  DriveOptions options;
  DifferentialDrive drive(options, Pose2());
  // Full speed ahead from rest: 0.6 m/s² means 1 s to 0.6 m/s, and never above 1.2 m/s.
  for (int i = 0; i < 100; ++i) drive.step(5.0, 0.0, 0.01);
  EXPECT_NEAR(drive.speed_mps(), 0.6, 1e-9);
  for (int i = 0; i < 300; ++i) drive.step(5.0, 0.0, 0.01);
  EXPECT_NEAR(drive.speed_mps(), options.max_speed_mps, 1e-12);
  for (int i = 0; i < 300; ++i) drive.step(0.0, 10.0, 0.01);
  EXPECT_NEAR(drive.turn_rate_radps(), deg_to_rad(options.max_turn_rate_deg_s), 1e-12);
  EXPECT_NEAR(drive.speed_mps(), 0.0, 1e-12);
}

TEST(DifferentialDrive, ConstantCommandsDriveExactArcs) {
  DriveOptions options;
  options.max_acceleration_mps2 = 1e6;
  options.max_turn_acceleration_deg_s2 = 1e8;
  DifferentialDrive drive(options, Pose2(1, 2, 0));
  // 0.5 m/s at 0.25 rad/s: a circle of radius 2; after π/0.25 s half a turn.
  const double duration = kPi / 0.25;
  const int steps = 10000;
  for (int i = 0; i < steps; ++i) drive.step(0.5, 0.25, duration / steps);
  EXPECT_TRUE(drive.pose().is_approx(Pose2(1, 6, kPi), 1e-6));
}

TEST(DifferentialDrive, ScriptedRouteReachesItsEnd) {
  const std::vector<Eigen::Vector2d> route = {{0, 0}, {10, 0}, {10, 8}, {2, 8}};
  DriveOptions options;
  const Trajectory samples = drive_route(route, options, 5.0);
  EXPECT_DOUBLE_EQ(samples.front().timestamp_s, 5.0);
  EXPECT_LT((samples.back().pose.translation() - route.back()).norm(),
            options.goal_tolerance_m + 0.05);
  // Never far from the polyline (corners cut by about the look-ahead distance at most).
  for (const auto& s : samples) {
    const Eigen::Vector2d p = s.pose.translation();
    const double d = std::min({std::abs(p.y()), std::abs(p.x() - 10.0), std::abs(p.y() - 8.0)});
    EXPECT_LT(d, options.lookahead_m) << p.transpose();
  }
  EXPECT_GT(path_length_m(samples), 24.0);
  EXPECT_LT(path_length_m(samples), 26.0);
}

TEST(FootprintCollision, SeesObjectsInItsHeightBandOnly) {
  World world;
  world.prisms.push_back({"wall", rectangle_footprint({2, -5}, {2.2, 5}), 0.0, 2.0});
  world.prisms.push_back({"kerb", rectangle_footprint({-3, -5}, {-2, 5}), 0.0, 0.03});
  world.cylinders.push_back({"pole", {0, 3}, 0.1, 0.0, 4.0});
  const FootprintCollision collision(world, 0.05, 1.3);
  EXPECT_FALSE(collision.collides({0, 0}, 0.45));
  EXPECT_EQ(collision.collides({1.6, 0}, 0.45), 0U);
  EXPECT_FALSE(collision.collides({-2.5, 0}, 0.45));  // the kerb is below the clearance
  EXPECT_EQ(collision.collides({0, 2.5}, 0.45), 2U);
  EXPECT_NEAR(collision.clearance({0, 0}), 2.0, 1e-12);
  EXPECT_NEAR(collision.clearance({0, 1.5}), 1.4, 1e-12);
}

TEST(RobotSimulation, StepsAreOneControlCycleWithScanOdometryAndTruth) {
  ScenarioOptions options = scenario_defaults("wheelchair-outdoor");
  RobotSimulationOptions robot = robot_simulation_options(options);
  robot.odometry.translation_noise_m_per_sqrt_m = 0.0;
  robot.odometry.rotation_noise_rad_per_sqrt_m = 0.0;
  robot.odometry.rotation_noise_rad_per_sqrt_rad = 0.0;
  robot.odometry.translation_scale_error = robot.odometry.rotation_scale_error = 0.0;
  RobotSimulation sim(scenario_world(options), robot, Pose2(7.5, 7.5, 0.0));
  EXPECT_DOUBLE_EQ(sim.control_period_s(), 0.1);
  const RobotStep first = sim.observe();
  EXPECT_EQ(first.scan.size(), 541U);
  EXPECT_GT(first.scan.hit_count(), 200U);
  RobotStep step;
  for (int i = 0; i < 50; ++i) step = sim.step(1.0, 0.0);
  EXPECT_NEAR(step.timestamp_s, 5.0, 1e-9);
  EXPECT_FALSE(step.collided);
  // Accelerating at 0.6 m/s² to 1.0 m/s: 5 s cover 5 - 1/(2·0.6) = 4.17 m.
  EXPECT_NEAR(step.truth.pose.x(), 7.5 + 5.0 - 1.0 / 1.2, 0.01);
  EXPECT_TRUE(
      step.odometry.pose.is_approx(Pose2::between(Pose2(7.5, 7.5, 0.0), step.truth.pose), 1e-9));
  EXPECT_TRUE(step.scan.odometry_pose->is_approx(step.odometry.pose));
  EXPECT_DOUBLE_EQ(step.scan.timestamp_s, step.timestamp_s);
}

TEST(RobotSimulation, StopsAtTheLastFreePoseWhenItWouldHitAWall) {
  ScenarioOptions options = scenario_defaults("wheelchair-outdoor");
  // Head north from the sidewalk straight at building b1 (its south face at y = 10).
  RobotSimulation sim(scenario_world(options), robot_simulation_options(options),
                      Pose2(15.0, 7.5, 0.5 * kPi));
  RobotStep step;
  int cycles = 0;
  while (!step.collided && cycles < 100) {
    step = sim.step(1.0, 0.0);
    ++cycles;
  }
  ASSERT_TRUE(step.collided);
  EXPECT_EQ(step.collided_with, "building_b1");
  EXPECT_EQ(sim.collisions(), 1U);
  EXPECT_NEAR(step.truth.pose.y(), 10.0 - options.drive.radius_m, 0.02);
  EXPECT_DOUBLE_EQ(sim.speed_mps(), 0.0);
  // The wall is 0.45 - 0.35 = 0.1 m ahead of the laser, inside the LMS100's 0.5 m minimum range:
  // the centre beam reads 0 (a no-return).
  EXPECT_EQ(step.scan.ranges_m[270], 0.0F);
}

TEST(RobotSimulation, RejectsAStartInsideAnObject) {
  ScenarioOptions options = scenario_defaults("wheelchair-outdoor");
  EXPECT_THROW(RobotSimulation(scenario_world(options), robot_simulation_options(options),
                               Pose2(15.0, 15.0, 0.0)),
               ConfigError);
}

}  // namespace
}  // namespace laserslam

// The control cycle in a synthetic world with a known pose: A* planning on the map the laser
// builds, replanning when the path is blocked, and VFH+ steering; against plain VFH, which the
// U-shaped trap of the wheelchair paper catches.
#include "laserslam/navigation/navigator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "laserslam/slam/known_pose_mapper.h"
#include "support/synthetic_scene.h"

namespace laserslam {
namespace {

using testing::LaserSpec;
using testing::SyntheticScene;

struct Outcome {
  NavigationState state = NavigationState::kDriving;
  PlanStatus plan_status = PlanStatus::kFound;
  bool collided = false;
  double time_s = 0.0;
  double driven_m = 0.0;
  std::size_t plans = 0;
  Pose2 final_pose;
};

// A unicycle at 10 Hz with exact pose, mapping its scans into an occupancy grid (unknown is
// free for the planner) over the area [-5, 25] x [-10, 10].
Outcome navigate(const SyntheticScene& world, Pose2 pose, const Eigen::Vector2d& goal,
                 const NavigatorOptions& options, double max_time_s = 120.0) {
  KnownPoseMapperOptions mapper_options;
  mapper_options.grid.resolution_m = 0.1;
  mapper_options.range_data.max_usable_range_m = 10.0;
  KnownPoseMapper mapper(mapper_options);
  Navigator navigator(options, goal);
  Rng rng = make_rng(1, 0);
  PlanningGridOptions planning;
  Outcome outcome;
  double speed = 0.0;
  std::optional<PlanningGrid> grid;
  for (int cycle = 0; cycle * 0.1 < max_time_s; ++cycle) {
    const double t = cycle * 0.1;
    const LaserScan scan = world.scan(pose, LaserSpec::lms100(), rng, t);
    mapper.insert(scan, pose);
    if (cycle % 5 == 0) {  // the planning grid is rebuilt twice a second, as in the pipeline
      grid = PlanningGrid::from_occupancy(mapper.grid(), {-5.0, -10.0}, {25.0, 10.0}, planning);
    }
    const NavigationCommand command = navigator.update(t, pose, scan, speed, &*grid);
    outcome.state = command.state;
    outcome.plan_status = command.plan_status;
    outcome.time_s = t;
    if (command.state != NavigationState::kDriving) break;
    speed = command.speed_mps;
    for (int i = 0; i < 10; ++i) {
      const Pose2 next =
          pose * Pose2(command.speed_mps * 0.01, 0.0, command.turn_rate_radps * 0.01);
      if (world.collides(next.translation(), 0.45)) {
        outcome.collided = true;
        break;
      }
      outcome.driven_m += (next.translation() - pose.translation()).norm();
      pose = next;
    }
    if (outcome.collided) break;
  }
  outcome.plans = navigator.plans();
  outcome.final_pose = pose;
  return outcome;
}

// The wheelchair paper's trap: a U (3 x 3 m) open towards the chair, the goal behind it.
SyntheticScene u_trap() {
  SyntheticScene world;
  world.add_polyline({{4.0, -1.5}, {7.0, -1.5}, {7.0, 1.5}, {4.0, 1.5}}, false);
  return world;
}

TEST(Navigator, PlainVfhIsTrappedInTheUAndReplanningEscapes) {
  NavigatorOptions plain;
  plain.use_planner = false;
  const Outcome trapped = navigate(u_trap(), Pose2(0, 0, 0), {11, 0}, plain);
  EXPECT_EQ(trapped.state, NavigationState::kStuck) << describe(trapped.state);
  EXPECT_FALSE(trapped.collided);
  // Stuck in or at the mouth of the U, never past it.
  EXPECT_LT(trapped.final_pose.x(), 7.0);

  const Outcome escaped = navigate(u_trap(), Pose2(0, 0, 0), {11, 0}, NavigatorOptions{});
  EXPECT_EQ(escaped.state, NavigationState::kReached) << describe(escaped.state);
  EXPECT_FALSE(escaped.collided);
  // The first plan runs straight through the unknown U; once the laser has seen its back wall
  // the path is blocked and the chair replans round it.
  EXPECT_GE(escaped.plans, 2U);
  EXPECT_LT(escaped.time_s, 90.0);
}

TEST(Navigator, DrivesRoundKnownObstaclesToTheGoal) {
  SyntheticScene world;
  world.add_box({3, -4}, {5, 1});
  world.add_box({9, -1}, {11, 5});
  world.add_circle({14, -1}, 0.2);
  const Outcome outcome = navigate(world, Pose2(0, 0, 0.5), {18, 0}, NavigatorOptions{});
  EXPECT_EQ(outcome.state, NavigationState::kReached) << describe(outcome.state);
  EXPECT_FALSE(outcome.collided);
  EXPECT_LT(outcome.driven_m, 1.3 * 18.0);
}

TEST(Navigator, UnreachableGoalIsReportedNotDrivenTo) {
  // The goal inside a closed 2 x 2 m box: once the laser has seen the box, no path remains.
  SyntheticScene world;
  world.add_box({7, -1}, {9, 1});
  const Outcome outcome = navigate(world, Pose2(0, 0, 0), {8, 0}, NavigatorOptions{});
  EXPECT_EQ(outcome.state, NavigationState::kNoPath);
  EXPECT_TRUE(outcome.plan_status == PlanStatus::kGoalBlocked ||
              outcome.plan_status == PlanStatus::kUnreachable)
      << describe(outcome.plan_status);
  EXPECT_FALSE(outcome.collided);
}

TEST(Navigator, GoalOutsideTheMapIsRefusedAtOnce) {
  SyntheticScene world;
  world.add_box({-5, -10}, {25, 10});
  const Outcome outcome = navigate(world, Pose2(0, 0, 0), {40, 0}, NavigatorOptions{});
  EXPECT_EQ(outcome.state, NavigationState::kNoPath);
  EXPECT_EQ(outcome.plan_status, PlanStatus::kGoalOutside);
  EXPECT_EQ(outcome.time_s, 0.0);
}

}  // namespace
}  // namespace laserslam

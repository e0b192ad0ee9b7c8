// VFH and VFH+ on synthetic LMS100 scans: free space, walls, doors, poles, the hysteresis, and
// short closed-loop drives of a unicycle through obstacles.
#include "laserslam/navigation/vector_field_histogram.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "support/synthetic_scene.h"

namespace laserslam {
namespace {

using testing::LaserSpec;
using testing::SyntheticScene;

LaserScan scan_at(const SyntheticScene& world, const Pose2& pose, std::uint64_t seed = 1) {
  Rng rng = make_rng(seed, 0);
  return world.scan(pose, LaserSpec::lms100(), rng);
}

VfhOptions plain_vfh() {
  VfhOptions options;
  options.variant = VfhVariant::kVfh;
  return options;
}

TEST(VectorFieldHistogram, FreeSpaceSteersAtTheTargetAtFullSpeed) {
  SyntheticScene world;
  world.add_box({-20, -20}, {20, 20});
  for (const auto& options : {VfhOptions{}, plain_vfh()}) {
    VectorFieldHistogram vfh(options);
    const SteeringCommand command = vfh.steer(scan_at(world, Pose2()), deg_to_rad(20.0), 0.0);
    EXPECT_FALSE(command.blocked);
    EXPECT_NEAR(command.direction_rad, deg_to_rad(20.0), deg_to_rad(3.0));
    EXPECT_GT(command.speed_mps, 0.3);
    EXPECT_GT(command.turn_rate_radps, 0.0);
  }
}

TEST(VectorFieldHistogram, UnseenBackIsBlocked) {
  SyntheticScene world;
  world.add_box({-20, -20}, {20, 20});
  VectorFieldHistogram vfh;
  vfh.steer(scan_at(world, Pose2()), 0.0, 0.0);
  EXPECT_TRUE(vfh.blocked()[vfh.sector_of(std::numbers::pi)]);
  EXPECT_FALSE(vfh.blocked()[vfh.sector_of(0.0)]);
  // A target straight behind: turn on the spot rather than drive.
  const SteeringCommand command = vfh.steer(scan_at(world, Pose2()), std::numbers::pi, 0.0);
  EXPECT_EQ(command.speed_mps, 0.0);
  EXPECT_NE(command.turn_rate_radps, 0.0);
}

TEST(VectorFieldHistogram, WallAheadIsAvoided) {
  // A 3 m wide wall 1.5 m ahead, centred on the path to a target straight ahead.
  SyntheticScene world;
  world.add_segment({1.5, -1.5}, {1.5, 1.5});
  for (const auto& options : {VfhOptions{}, plain_vfh()}) {
    VectorFieldHistogram vfh(options);
    const SteeringCommand command = vfh.steer(scan_at(world, Pose2()), 0.0, 0.5);
    EXPECT_FALSE(command.blocked);
    EXPECT_GT(std::abs(command.direction_rad), std::atan2(1.5, 1.5)) << "past the wall's end";
    EXPECT_TRUE(vfh.blocked()[vfh.sector_of(0.0)]);
  }
}

TEST(VectorFieldHistogram, PlusEnlargesObstaclesByTheChairsWidth) {
  // A door 1.0 m wide 1.5 m ahead: too narrow for a 0.9 m chair plus margins. Plain VFH sees a
  // free valley through it; VFH+ (radius 0.45 + 0.15) does not. A 1.8 m door is open to both.
  for (const double door : {1.0, 1.8}) {
    SyntheticScene world;
    world.add_segment({1.5, door / 2}, {1.5, 6.0});
    world.add_segment({1.5, -door / 2}, {1.5, -6.0});
    VectorFieldHistogram plus;
    VectorFieldHistogram plain(plain_vfh());
    const LaserScan scan = scan_at(world, Pose2());
    plus.steer(scan, 0.0, 0.3);
    plain.steer(scan, 0.0, 0.3);
    EXPECT_FALSE(plain.blocked()[plain.sector_of(0.0)]) << door;
    EXPECT_EQ(plus.blocked()[plus.sector_of(0.0)], door < 1.2) << door;
  }
}

TEST(VectorFieldHistogram, ThinPoleBlocksItsEnlargedSpan) {
  SyntheticScene world;
  world.add_circle({1.8, 0.0}, 0.05);
  VectorFieldHistogram vfh;
  const SteeringCommand command = vfh.steer(scan_at(world, Pose2()), 0.0, 0.5);
  // The pole, enlarged by 0.6 m, spans ±asin(0.6/1.75) ≈ ±20°.
  EXPECT_TRUE(vfh.blocked()[vfh.sector_of(0.0)]);
  EXPECT_TRUE(vfh.blocked()[vfh.sector_of(deg_to_rad(15.0))]);
  EXPECT_FALSE(vfh.blocked()[vfh.sector_of(deg_to_rad(30.0))]);
  EXPECT_GT(std::abs(command.direction_rad), deg_to_rad(18.0));
}

TEST(VectorFieldHistogram, HysteresisKeepsASectorsStateBetweenThresholds) {
  // Magnitude 1 − (d/3)²: blocked above 0.6 (d < 1.90 m), free below 0.4 (d > 2.32 m).
  const auto at = [](double distance) {
    SyntheticScene world;
    world.add_circle({distance + 0.1, 0.0}, 0.1);
    return scan_at(world, Pose2());
  };
  VectorFieldHistogram vfh;
  vfh.steer(at(2.1), 0.0, 0.0);
  EXPECT_FALSE(vfh.blocked()[vfh.sector_of(0.0)]) << "never blocked: stays free";
  vfh.steer(at(1.7), 0.0, 0.0);
  EXPECT_TRUE(vfh.blocked()[vfh.sector_of(0.0)]);
  vfh.steer(at(2.1), 0.0, 0.0);
  EXPECT_TRUE(vfh.blocked()[vfh.sector_of(0.0)]) << "between the thresholds: stays blocked";
  vfh.steer(at(2.6), 0.0, 0.0);
  EXPECT_FALSE(vfh.blocked()[vfh.sector_of(0.0)]);
}

TEST(VectorFieldHistogram, SlowsDownNearObstaclesAhead) {
  SyntheticScene far_world;
  far_world.add_box({-20, -20}, {20, 20});
  SyntheticScene near_world = far_world;
  near_world.add_segment({1.2, -3.0}, {1.2, -0.65});  // a wall close on the right
  near_world.add_segment({1.2, 3.0}, {1.2, 0.65});    // and on the left: a 1.3 m gap ahead
  VfhOptions options;
  options.safety_distance_m = 0.05;
  VectorFieldHistogram vfh(options);
  const double fast = vfh.steer(scan_at(far_world, Pose2()), 0.0, 0.0).speed_mps;
  VectorFieldHistogram near_vfh(options);
  const double slow = near_vfh.steer(scan_at(near_world, Pose2()), 0.0, 0.0).speed_mps;
  EXPECT_GT(fast, 0.9);
  EXPECT_LT(slow, fast);
}

// A unicycle driven by VFH+ towards a goal, 10 Hz, collisions checked against the world.
struct Drive {
  bool reached = false;
  bool collided = false;
  double time_s = 0.0;
};

Drive drive_to(const SyntheticScene& world, Pose2 pose, const Eigen::Vector2d& goal,
               const VfhOptions& options, double max_time_s, std::uint64_t seed) {
  VectorFieldHistogram vfh(options);
  Rng rng = make_rng(seed, 0);
  Drive result;
  double speed = 0.0;
  for (double t = 0.0; t < max_time_s; t += 0.1) {
    if ((goal - pose.translation()).norm() < 0.3) {
      result.reached = true;
      result.time_s = t;
      return result;
    }
    const Eigen::Vector2d to = pose.inverse() * goal;
    const SteeringCommand c =
        vfh.steer(world.scan(pose, LaserSpec::lms100(), rng), std::atan2(to.y(), to.x()), speed);
    speed = c.speed_mps;
    for (int i = 0; i < 10; ++i) {
      pose = pose * Pose2(c.speed_mps * 0.01, 0.0, c.turn_rate_radps * 0.01);
      if (world.collides(pose.translation(), options.robot_radius_m)) {
        result.collided = true;
        return result;
      }
    }
  }
  return result;
}

TEST(VectorFieldHistogram, PlusDrivesThroughAPoleFieldWithoutCollisions) {
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SyntheticScene world;
    world.add_box({-2, -6}, {22, 6});
    Rng rng = make_rng(seed, 1);
    for (int i = 0; i < 12; ++i) {
      world.add_circle({3.0 + 15.0 * uniform01(rng), -4.5 + 9.0 * uniform01(rng)},
                       0.05 + 0.15 * uniform01(rng));
    }
    const Drive d = drive_to(world, Pose2(0, 0, 0), {20, 0}, VfhOptions{}, 60.0, seed);
    EXPECT_FALSE(d.collided) << "seed " << seed;
    reached += d.reached ? 1 : 0;
  }
  EXPECT_GE(reached, 9);
}

TEST(VectorFieldHistogram, PlainVfhIsTrappedByAUShape) {
  // The wheelchair paper's failure: a U open towards the chair with the goal behind it. Both
  // variants drive in and cannot get out (the way out points away from the goal). Only a
  // planner that knows the U can lead round it (navigation_test).
  SyntheticScene world;
  world.add_polyline({{4.0, -1.5}, {7.0, -1.5}, {7.0, 1.5}, {4.0, 1.5}}, false);
  for (const auto& options : {plain_vfh(), VfhOptions{}}) {
    const Drive d = drive_to(world, Pose2(0, 0, 0), {10, 0}, options, 60.0, 3);
    EXPECT_FALSE(d.reached) << (options.variant == VfhVariant::kVfh ? "VFH" : "VFH+");
    EXPECT_FALSE(d.collided);
  }
}

TEST(VfhOptions, RejectsAbsurdValues) {
  VfhOptions options;
  options.sector_deg = 7.0;  // does not divide 360
  EXPECT_THROW(VectorFieldHistogram{options}, ConfigError);
  options = {};
  options.threshold_low = 0.9;
  EXPECT_THROW(VectorFieldHistogram{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam

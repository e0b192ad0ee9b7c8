// Ray casting against analytic answers: walls, floor, ceiling, caps, cylinders.
#include "laserslam/sim/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"

namespace laserslam {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;

World wall_world(double ceiling = 0.0) {
  World world;
  // A wall whose near face is the plane x = 5, from the floor to 2 m.
  world.prisms.push_back({"wall", rectangle_footprint({5.0, -10.0}, {5.2, 10.0}), 0.0, 2.0});
  if (ceiling > 0.0) world.ceiling_height_m = ceiling;
  return world;
}

Vector3d direction(double yaw, double pitch_down) {
  return {std::cos(pitch_down) * std::cos(yaw), std::cos(pitch_down) * std::sin(yaw),
          -std::sin(pitch_down)};
}

TEST(RayCaster, LevelBeamHitsWallAtItsDistance) {
  const RayCaster caster(wall_world());
  const RayHit hit = caster.cast({0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, 20.0);
  ASSERT_EQ(hit.surface, Surface::kSide);
  EXPECT_NEAR(hit.range_m, 5.0, 1e-12);
  EXPECT_EQ(caster.world().object_name(static_cast<std::size_t>(hit.object)), "wall");
  EXPECT_TRUE(hit.normal.isApprox(Vector3d(-1, 0, 0), 1e-12));
}

TEST(RayCaster, ObliqueBeamHitsWallAtFiveOverCosine) {
  const RayCaster caster(wall_world());
  const double yaw = 0.6;
  const RayHit hit = caster.cast({0.0, 0.0, 1.0}, direction(yaw, 0.0), 20.0);
  EXPECT_NEAR(hit.range_m, 5.0 / std::cos(yaw), 1e-12);
  // Incidence: cos = |beam · normal|.
  EXPECT_NEAR(-hit.normal.dot(direction(yaw, 0.0)), std::cos(yaw), 1e-12);
}

TEST(RayCaster, BeyondMaximumRangeIsNoHit) {
  const RayCaster caster(wall_world());
  EXPECT_FALSE(caster.cast({0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, 4.99).hit());
  EXPECT_FALSE(
      caster.cast({0.0, 0.0, 1.0}, {-1.0, 0.0, 0.0}, 100.0).hit());  // away from the wall, level
}

TEST(RayCaster, TiltedBeamHitsFloorAtHeightOverTangent) {
  const RayCaster caster(wall_world());
  const double h = 0.72;
  for (const double pitch_deg : {10.0, 20.0, 30.0}) {
    const double pitch = pitch_deg * kPi / 180.0;
    const RayHit hit = caster.cast({0.0, 0.0, h}, direction(kPi / 2, pitch), 20.0);
    ASSERT_EQ(hit.surface, Surface::kFloor) << pitch_deg;
    // Slant range h / sin(pitch); horizontal distance h / tan(pitch).
    EXPECT_NEAR(hit.range_m, h / std::sin(pitch), 1e-12);
    EXPECT_NEAR(hit.range_m * std::cos(pitch), h / std::tan(pitch), 1e-12);
    EXPECT_TRUE(hit.normal.isApprox(Vector3d::UnitZ(), 1e-12));
  }
}

TEST(RayCaster, TiltedBeamTowardsWallHitsWallOrFloorWhicheverIsFirst) {
  const RayCaster caster(wall_world());
  // From 1 m high towards the wall at 5 m: below atan(1/5) the wall, above it the floor.
  const double critical = std::atan(1.0 / 5.0);
  const RayHit wall = caster.cast({0.0, 0.0, 1.0}, direction(0.0, critical - 0.01), 20.0);
  EXPECT_EQ(wall.surface, Surface::kSide);
  EXPECT_NEAR(wall.range_m, 5.0 / std::cos(critical - 0.01), 1e-12);
  const RayHit floor = caster.cast({0.0, 0.0, 1.0}, direction(0.0, critical + 0.01), 20.0);
  EXPECT_EQ(floor.surface, Surface::kFloor);
  EXPECT_NEAR(floor.range_m, 1.0 / std::sin(critical + 0.01), 1e-12);
}

TEST(RayCaster, UpwardBeamHitsCeilingOrPassesOverLowWall) {
  const RayCaster caster(wall_world(2.6));
  // 1.7 m high, pitched 20° up away from the wall: the ceiling 0.9 m above.
  const double up = 20.0 * kPi / 180.0;
  const RayHit hit = caster.cast({0.0, 0.0, 1.7}, direction(kPi, -up), 20.0);
  ASSERT_EQ(hit.surface, Surface::kCeiling);
  EXPECT_NEAR(hit.range_m, 0.9 / std::sin(up), 1e-12);
  EXPECT_TRUE(hit.normal.isApprox(-Vector3d::UnitZ(), 1e-12));
  // Towards the 2 m wall at 5 m: at 5 m the beam is at 1.7 + 5 tan(5°) = 2.14 m, above the wall;
  // it goes on to the ceiling.
  const double shallow = 5.0 * kPi / 180.0;
  const RayHit over = caster.cast({0.0, 0.0, 1.7}, direction(0.0, -shallow), 30.0);
  EXPECT_EQ(over.surface, Surface::kCeiling);
  EXPECT_NEAR(over.range_m, 0.9 / std::sin(shallow), 1e-9);
}

TEST(RayCaster, LowObjectIsSeenOnlyByATiltedBeam) {
  World world;
  // A flower bed 0.3 m high whose near side is at x = 3.
  world.prisms.push_back({"bed", rectangle_footprint({3.0, -0.5}, {5.28, 0.5}), 0.0, 0.3});
  const RayCaster caster(world);
  const Vector3d laser(0.0, 0.0, 0.72);
  EXPECT_FALSE(caster.cast(laser, direction(0.0, 0.0), 8.0).hit());
  // Tilted 10°: at 3 m the beam is at 0.72 - 3 tan(10°) = 0.19 m: it hits the side.
  const double tilt = 10.0 * kPi / 180.0;
  const RayHit side = caster.cast(laser, direction(0.0, tilt), 8.0);
  ASSERT_EQ(side.surface, Surface::kSide);
  EXPECT_NEAR(side.range_m * std::cos(tilt), 3.0, 1e-12);
  // Tilted 5°: at 3 m the beam is still at 0.46 m; it comes down to 0.3 m at 4.80 m, over the
  // bed's top face.
  const double shallow = 5.0 * kPi / 180.0;
  const RayHit top = caster.cast(laser, direction(0.0, shallow), 8.0);
  ASSERT_EQ(top.surface, Surface::kTop);
  EXPECT_NEAR(top.range_m * std::cos(shallow), 0.42 / std::tan(shallow), 1e-9);
  EXPECT_TRUE(top.normal.isApprox(Vector3d::UnitZ(), 1e-12));
}

TEST(RayCaster, TableTopHasAnUndersideAndTheBeamPassesBetweenItsLegs) {
  World world;
  world.prisms.push_back({"top", rectangle_footprint({2.0, -0.5}, {3.0, 0.5}), 0.70, 0.75});
  const RayCaster caster(world);
  // A level beam at 0.72 m hits the top's edge; at 0.5 m it passes under it.
  EXPECT_NEAR(caster.cast({0, 0, 0.72}, {1, 0, 0}, 10.0).range_m, 2.0, 1e-12);
  EXPECT_FALSE(caster.cast({0, 0, 0.5}, {1, 0, 0}, 10.0).hit());
  // Looking up from below: the underside.
  const RayHit under = caster.cast({2.5, 0.0, 0.2}, {0, 0, 1}, 10.0);
  ASSERT_EQ(under.surface, Surface::kBottom);
  EXPECT_NEAR(under.range_m, 0.5, 1e-12);
}

TEST(RayCaster, CylinderHitAtCentreDistanceMinusRadius) {
  World world;
  world.cylinders.push_back({"pole", {6.0, 0.0}, 0.1, 0.0, 4.0});
  const RayCaster caster(world);
  const RayHit hit = caster.cast({0, 0, 0.45}, {1, 0, 0}, 18.0);
  ASSERT_EQ(hit.surface, Surface::kSide);
  EXPECT_NEAR(hit.range_m, 5.9, 1e-12);
  EXPECT_TRUE(hit.normal.isApprox(Vector3d(-1, 0, 0), 1e-12));
  // Tangent-ish beam at lateral offset 0.06: range = 6 - sqrt(0.1² - 0.06²).
  const RayHit off = caster.cast({0, 0.06, 0.45}, {1, 0, 0}, 18.0);
  EXPECT_NEAR(off.range_m, 6.0 - std::sqrt(0.01 - 0.0036), 1e-12);
  EXPECT_FALSE(caster.cast({0, 0.11, 0.45}, {1, 0, 0}, 18.0).hit());
  // Over the top of a pole 4 m high from 5 m up, looking down at 45°: the disc on top.
  const Vector3d down = Vector3d(1, 0, -1).normalized();
  const RayHit cap = caster.cast({5.0, 0.0, 5.0}, down, 18.0);
  ASSERT_EQ(cap.surface, Surface::kTop);
  EXPECT_NEAR(cap.range_m, std::sqrt(2.0), 1e-12);
}

TEST(RayCaster, ConcavePolygonFacesAndCaps) {
  World world;
  // An L-shaped low block: the notch at x 1..2, y 1..2 is empty.
  world.prisms.push_back({"l", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.0, 0.5});
  const RayCaster caster(world);
  // Straight down into the notch: floor; into the block: its top.
  EXPECT_EQ(caster.cast({1.5, 1.5, 1.0}, {0, 0, -1}, 5.0).surface, Surface::kFloor);
  const RayHit top = caster.cast({0.5, 1.5, 1.0}, {0, 0, -1}, 5.0);
  EXPECT_EQ(top.surface, Surface::kTop);
  EXPECT_NEAR(top.range_m, 0.5, 1e-12);
  // Level through the notch from the right, at y = 1.5: the inner face x = 1.
  EXPECT_NEAR(caster.cast({3.0, 1.5, 0.2}, {-1, 0, 0}, 5.0).range_m, 2.0, 1e-12);
}

TEST(RayCaster, GridIndexGivesTheSameAnswersAsOneBigCell) {
  // The same world with the default grid and with one cell holding every face (brute force).
  World world;
  Rng rng = make_rng(7, 0);
  for (int i = 0; i < 60; ++i) {
    const Vector2d c(20.0 * uniform01(rng), 20.0 * uniform01(rng));
    const double base = uniform01(rng) < 0.3 ? 0.5 * uniform01(rng) : 0.0;
    if (i % 3 == 0) {
      world.cylinders.push_back({"c" + std::to_string(i), c, 0.05 + 0.3 * uniform01(rng), base,
                                 base + 0.2 + 2.0 * uniform01(rng)});
    } else {
      world.prisms.push_back({"p" + std::to_string(i),
                              box_footprint(c, 0.1 + 2.0 * uniform01(rng),
                                            0.1 + 1.0 * uniform01(rng), 3.0 * uniform01(rng)),
                              base, base + 0.2 + 2.0 * uniform01(rng)});
    }
  }
  world.ceiling_height_m = 2.8;
  RayCasterOptions fine;
  fine.cell_size_m = 0.3;
  RayCasterOptions single;
  single.cell_size_m = 1000.0;
  const RayCaster indexed(world, fine);
  const RayCaster brute(world, single);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vector3d origin(-2.0 + 24.0 * uniform01(rng), -2.0 + 24.0 * uniform01(rng),
                          0.1 + 2.5 * uniform01(rng));
    const double yaw = 2.0 * kPi * uniform01(rng);
    const double pitch = (uniform01(rng) - 0.5) * 0.8;
    const Vector3d d = direction(yaw, pitch);
    const RayHit a = indexed.cast(origin, d, 15.0);
    const RayHit b = brute.cast(origin, d, 15.0);
    ASSERT_EQ(a.surface, b.surface) << i;
    ASSERT_EQ(a.object, b.object) << i;
    if (a.hit()) {
      ASSERT_NEAR(a.range_m, b.range_m, 1e-9) << i;
      hits += a.surface == Surface::kSide || a.surface == Surface::kTop ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 2000);  // the comparison covered many object hits
}

TEST(RayCaster, RejectsInvalidWorldsAndOptions) {
  World world;
  world.prisms.push_back({"bad", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 0.0, 1.0});
  EXPECT_THROW(RayCaster{world}, ConfigError);
  RayCasterOptions options;
  options.cell_size_m = 0.0;
  EXPECT_THROW(RayCaster(wall_world(), options), ConfigError);
}

}  // namespace
}  // namespace laserslam

#include "laserslam/perception/attitude_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;

LaserScan three_beams(float range) {
  LaserScan scan;
  scan.angle_min_rad = -kPi / 2;
  scan.angle_increment_rad = kPi / 2;
  scan.range_max_m = 4.0;
  scan.ranges_m = {range, range, range};
  return scan;
}

AttitudeProjectionOptions no_floor_or_ceiling() {
  AttitudeProjectionOptions options;
  options.laser_height_m = 100.0;  // nothing reaches the floor
  options.floor_margin_m = 0.0;
  options.ceiling_height_m = 0.0;
  return options;
}

TEST(AttitudeProjection, LevelScanIsUnchanged) {
  const AttitudeProjector projector(no_floor_or_ceiling());
  const ProjectedScan projected = projector.project(three_beams(2.0F), Attitude{});
  ASSERT_EQ(projected.scan.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(projected.scan.ranges_m[i], 2.0F);
    EXPECT_NEAR(projected.scan.angle(i), -kPi / 2 + i * kPi / 2, 1e-12);
  }
}

TEST(AttitudeProjection, PitchShortensTheForwardBeamOnly) {
  // Pitched down 30°: the forward beam (angle 0) ends 2·cos30° ahead and 1 m lower; the side
  // beams (±90°) lie along the pitch axis and stay horizontal.
  const AttitudeProjector projector(no_floor_or_ceiling());
  const ProjectedScan projected =
      projector.project(three_beams(2.0F), Attitude{0, deg_to_rad(30), 0});
  ASSERT_EQ(projected.scan.size(), 3U);
  EXPECT_NEAR(projected.scan.ranges_m[1], 2.0 * std::cos(deg_to_rad(30)), 1e-6);
  EXPECT_NEAR(projected.scan.angle(1), 0.0, 1e-12);
  EXPECT_NEAR(projected.scan.ranges_m[0], 2.0, 1e-6);
  EXPECT_NEAR(projected.scan.ranges_m[2], 2.0, 1e-6);
}

TEST(AttitudeProjection, RolledScanHandComputedPoint) {
  // Beam at +45°, range 2, roll 20°: sensor point (√2, √2, 0) → world (√2, √2·cos20°, √2·sin20°).
  LaserScan scan;
  scan.angle_min_rad = kPi / 4;
  scan.angle_increment_rad = 0.0;
  scan.range_max_m = 4.0;
  scan.ranges_m = {2.0F};
  const AttitudeProjector projector(no_floor_or_ceiling());
  const ProjectedScan projected = projector.project(scan, Attitude{deg_to_rad(20), 0, 0});
  const double x = std::sqrt(2.0);
  const double y = std::sqrt(2.0) * std::cos(deg_to_rad(20));
  ASSERT_EQ(projected.scan.size(), 1U);
  EXPECT_NEAR(projected.scan.ranges_m[0], std::hypot(x, y), 1e-6);
  EXPECT_NEAR(projected.scan.angle(0), std::atan2(y, x), 1e-9);
  const Eigen::Vector2d p = projected.scan.point(0);
  EXPECT_NEAR(p.x(), x, 1e-6);
  EXPECT_NEAR(p.y(), y, 1e-6);
}

TEST(AttitudeProjection, YawIsLeftToTheEstimator) {
  const AttitudeProjector projector(no_floor_or_ceiling());
  const ProjectedScan projected = projector.project(three_beams(2.0F), Attitude{0, 0, 1.0});
  EXPECT_NEAR(projected.scan.angle(1), 0.0, 1e-12);
}

TEST(AttitudeProjection, MountingOffsetIsApplied) {
  AttitudeProjectionOptions options = no_floor_or_ceiling();
  options.mounting_pitch_rad = deg_to_rad(30);
  const AttitudeProjector projector(options);
  const ProjectedScan projected = projector.project(three_beams(2.0F), Attitude{});
  EXPECT_NEAR(projected.scan.ranges_m[1], 2.0 * std::cos(deg_to_rad(30)), 1e-6);
}

TEST(FloorCeilingRemoval, DropsFloorAndCeilingHitsOnly) {
  AttitudeProjectionOptions options;
  options.laser_height_m = 1.7;
  options.floor_margin_m = 0.1;
  options.ceiling_height_m = 2.6;
  options.ceiling_margin_m = 0.1;
  const AttitudeProjector projector(options);
  // Pitched down 45°: a 1.7·√2 m forward beam ends on the floor; shorter ones end in the air.
  LaserScan scan = three_beams(1.0F);
  scan.ranges_m[1] = static_cast<float>(1.7 * std::sqrt(2.0));
  ProjectedScan down = projector.project(scan, Attitude{0, deg_to_rad(45), 0});
  EXPECT_EQ(down.counts.floor, 1U);
  EXPECT_EQ(down.counts.kept, 2U);
  scan.ranges_m[1] = 1.0F;  // ends 0.7 m above the floor: a low obstacle, kept
  down = projector.project(scan, Attitude{0, deg_to_rad(45), 0});
  EXPECT_EQ(down.counts.floor, 0U);
  EXPECT_EQ(down.counts.kept, 3U);
  // Pitched up 30°: a beam that rises 0.9 m ends at the 2.6 m ceiling.
  scan.ranges_m[1] = 1.8F;
  const ProjectedScan up = projector.project(scan, Attitude{0, deg_to_rad(-30), 0});
  EXPECT_EQ(up.counts.ceiling, 1U);
  EXPECT_EQ(up.counts.kept, 2U);
}

TEST(FloorCeilingRemoval, NoReturnsAreKeptAsNoReturns) {
  AttitudeProjectionOptions options;
  const AttitudeProjector projector(options);
  LaserScan scan = three_beams(0.0F);  // three no-returns
  const ProjectedScan projected = projector.project(scan, Attitude{0, deg_to_rad(40), 0});
  ASSERT_EQ(projected.scan.size(), 3U);
  EXPECT_EQ(projected.scan.hit_count(), 0U);
}

TEST(AttitudeProjection, RejectsAbsurdHeights) {
  AttitudeProjectionOptions options;
  options.laser_height_m = -1.0;
  EXPECT_THROW(AttitudeProjector{options}, ConfigError);
  options = {};
  options.ceiling_height_m = 1.0;  // below the laser
  EXPECT_THROW(AttitudeProjector{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam

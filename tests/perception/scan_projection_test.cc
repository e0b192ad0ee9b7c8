// A tilted scan taken to 3D, projected on the horizontal plane and classified by height.
#include "laserslam/perception/scan_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/perception/laser_rig.h"

namespace laserslam {
namespace {

constexpr double kLaserHeight = 0.5;

LaserScan empty_scan(int beams) {
  LaserScan scan;
  scan.angle_min_rad = -std::numbers::pi / 2.0;
  scan.angle_increment_rad = std::numbers::pi / (beams - 1);
  scan.range_max_m = 8.0;
  scan.ranges_m.assign(static_cast<std::size_t>(beams), 0.0F);
  return scan;
}

TEST(HeightClasses, ThresholdsAreTheGroundMarginAndTheLaserHeightLessItsMargin) {
  HeightClassOptions options;
  options.ground_margin_m = 0.05;
  options.obstacle_margin_m = 0.10;
  EXPECT_EQ(classify_height(-0.02, kLaserHeight, options), HeightClass::kGround);
  EXPECT_EQ(classify_height(0.0499, kLaserHeight, options), HeightClass::kGround);
  EXPECT_EQ(classify_height(0.05, kLaserHeight, options), HeightClass::kLowObject);
  EXPECT_EQ(classify_height(0.30, kLaserHeight, options), HeightClass::kLowObject);
  EXPECT_EQ(classify_height(0.3999, kLaserHeight, options), HeightClass::kLowObject);
  EXPECT_EQ(classify_height(0.40, kLaserHeight, options), HeightClass::kObstacle);
  EXPECT_EQ(classify_height(0.50, kLaserHeight, options), HeightClass::kObstacle);
  EXPECT_EQ(classify_height(1.80, kLaserHeight, options), HeightClass::kObstacle);
  // A higher laser raises the bar for tall obstacles, not for the ground.
  EXPECT_EQ(classify_height(0.45, 0.8, options), HeightClass::kLowObject);
  EXPECT_EQ(classify_height(0.04, 0.8, options), HeightClass::kGround);
}

TEST(ScanProjection, TiltedScanOnFlatGroundLiesOnTheGroundCurve) {
  // Laser 0.5 m up, tilted 20°: beam a has depression asin(cos a · sin 20°) and meets the
  // ground at range 0.5 / (cos a · sin 20°), i.e. at forward distance 0.5 / tan 20° for every
  // beam, spread sideways by r sin a.
  const double tilt = deg_to_rad(20.0);
  LaserRigOptions rig;
  rig.gimbal_position_m = {0.0, 0.0, kLaserHeight};
  LaserScan scan = empty_scan(181);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double c = std::cos(scan.angle(i));
    scan.ranges_m[i] = c > 0.07 ? static_cast<float>(kLaserHeight / (c * std::sin(tilt))) : 0.0F;
  }
  const Eigen::Isometry3d laser = map_from_laser(Eigen::Isometry3d::Identity(), rig, tilt);
  const ProjectedGimbalScan projected =
      project_scan(scan, tilt, laser, 0.0, ScanProjectionOptions{});
  EXPECT_NEAR(projected.laser_height_m, kLaserHeight, 1e-12);
  std::size_t checked = 0;
  for (const auto& point : projected.points) {
    EXPECT_NEAR(point.height_m, 0.0, 1e-5);
    EXPECT_NEAR(point.point_m.x(), kLaserHeight / std::tan(tilt), 1e-5);
    EXPECT_EQ(point.height_class, HeightClass::kGround);
    ++checked;
  }
  EXPECT_GT(checked, 150U);
  // Beams near ±90° read no return (beyond 8 m): free space up to where they would meet the
  // ground, never a hit.
  EXPECT_EQ(projected.points.size() + projected.free_ends_m.size(), scan.size());
  for (const auto& end : projected.free_ends_m) EXPECT_GE(end.z(), -1e-9);
}

TEST(ScanProjection, BoxFaceIsALowObjectAndTheWallBehindAnObstacle) {
  // Looking east, tilted 10°: the forward beam meets a box face 1.2 m ahead of the body (1 m
  // from the pivot) at height 0.5 - tan 10° = 0.324 m (low object); a level scan sees a wall
  // 3 m ahead (obstacle).
  LaserRigOptions rig;
  rig.gimbal_position_m = {0.2, 0.0, kLaserHeight};
  const double tilt = deg_to_rad(10.0);
  LaserScan scan = empty_scan(3);
  const double forward = 1.2 - 0.2;  // from the pivot
  scan.ranges_m[1] = static_cast<float>(forward / std::cos(tilt));
  const Eigen::Isometry3d body = map_from_body({4.0, -1.0, 0.0}, Attitude{});
  ProjectedGimbalScan projected =
      project_scan(scan, tilt, map_from_laser(body, rig, tilt), 0.0, {});
  ASSERT_EQ(projected.points.size(), 1U);
  EXPECT_NEAR(projected.points[0].point_m.x(), 5.2, 1e-6);
  EXPECT_NEAR(projected.points[0].point_m.y(), -1.0, 1e-6);
  EXPECT_NEAR(projected.points[0].height_m, 0.5 - forward * std::tan(tilt), 1e-6);
  EXPECT_EQ(projected.points[0].height_class, HeightClass::kLowObject);
  scan.ranges_m[1] = 2.8F;
  projected = project_scan(scan, 0.0, map_from_laser(body, rig, 0.0), 0.0, {});
  ASSERT_EQ(projected.points.size(), 1U);
  EXPECT_NEAR(projected.points[0].point_m.x(), 7.0, 1e-6);
  EXPECT_EQ(projected.points[0].height_class, HeightClass::kObstacle);
}

TEST(ScanProjection, HeightsAreAboveTheGroundUnderThePlatform) {
  LaserRigOptions rig;
  rig.gimbal_position_m = {0.0, 0.0, kLaserHeight};
  LaserScan scan = empty_scan(3);
  scan.ranges_m[1] = 2.0F;
  // The same level scan with the ground at z = 10 (GPS altitude): same classes.
  const Eigen::Isometry3d body = map_from_body({0.0, 0.0, 10.0}, Attitude{});
  const ProjectedGimbalScan projected =
      project_scan(scan, 0.0, map_from_laser(body, rig, 0.0), 10.0, {});
  EXPECT_NEAR(projected.points[0].height_m, kLaserHeight, 1e-12);
  EXPECT_EQ(projected.points[0].height_class, HeightClass::kObstacle);
}

TEST(ScanProjection, RejectsNegativeMargins) {
  ScanProjectionOptions options;
  options.height.ground_margin_m = -0.1;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

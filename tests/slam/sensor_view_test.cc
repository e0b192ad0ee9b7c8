#include "laserslam/slam/sensor_view.h"

#include <gtest/gtest.h>

#include <cmath>

namespace laserslam {
namespace {

// A 270° scan at 1° steps whose beams all end at `range_m`.
LaserScan uniform_scan(float range_m) {
  LaserScan scan;
  scan.angle_min_rad = -135.0 * M_PI / 180.0;
  scan.angle_increment_rad = M_PI / 180.0;
  scan.range_min_m = 0.05;
  scan.range_max_m = 18.0;
  scan.ranges_m.assign(271, range_m);
  return scan;
}

TEST(SensorView, SeesInsideTheFieldOfViewAndRangeOnly) {
  const SensorView view = SensorView::of(uniform_scan(18.0F));
  const Pose2 pose(1.0, 1.0, 0.0);
  EXPECT_TRUE(view.sees(pose, {6.0, 1.0}, 1.0, 0.5, 18.0));
  EXPECT_FALSE(view.sees(pose, {-4.0, 1.0}, 1.0, 0.5, 18.0)) << "behind: outside 270°";
  EXPECT_FALSE(view.sees(pose, {18.5, 1.0}, 1.0, 0.5, 18.0)) << "beyond range - margin";
  EXPECT_FALSE(view.sees(pose, {9.0, 1.0}, 1.0, 0.5, 8.0)) << "beyond the usable limit";
  EXPECT_FALSE(view.sees(pose, {1.1, 1.0}, 1.0, 0.5, 18.0)) << "closer than the laser sees";
}

TEST(SensorView, ALandmarkBehindANearerHitIsOccluded) {
  LaserScan scan = uniform_scan(18.0F);
  scan.ranges_m[135] = 2.0F;  // the beam straight ahead hit something at 2 m
  const SensorView view = SensorView::of(scan);
  EXPECT_FALSE(view.sees(Pose2(), {5.0, 0.0}, 1.0, 0.5, 18.0));
  EXPECT_TRUE(view.sees(Pose2(), {2.2, 0.0}, 1.0, 0.5, 18.0)) << "within the occlusion margin";
  EXPECT_TRUE(view.sees(Pose2(), {5.0 * std::cos(0.2), 5.0 * std::sin(0.2)}, 1.0, 0.5, 18.0));
}

TEST(SensorView, NoReturnBeamsSawFreeSpaceToMaximumRange) {
  LaserScan scan = uniform_scan(18.0F);
  scan.ranges_m[135] = 0.0F;  // no return
  scan.ranges_m[136] = std::nanf("");
  const SensorView view = SensorView::of(scan);
  EXPECT_FLOAT_EQ(view.ranges_m[135], 18.0F);
  EXPECT_FLOAT_EQ(view.ranges_m[136], 18.0F);
  EXPECT_TRUE(view.sees(Pose2(), {5.0, 0.0}, 1.0, 0.5, 18.0));
}

TEST(SensorView, UsesTheLaserMounting) {
  LaserScan scan = uniform_scan(18.0F);
  scan.laser_offset = Pose2(0.0, 0.0, M_PI);  // mounted facing backwards
  const SensorView view = SensorView::of(scan);
  EXPECT_TRUE(view.sees(Pose2(), {-5.0, 0.0}, 1.0, 0.5, 18.0));
  EXPECT_FALSE(view.sees(Pose2(), {5.0, 0.0}, 1.0, 0.5, 18.0));
}

TEST(ToBaseFrame, MovesPositionsAndRotatesCovariances) {
  Landmark corner;
  corner.position_m = {2.0, 0.0};
  corner.covariance = Eigen::Vector2d(0.04, 0.01).asDiagonal();
  const std::vector<Landmark> in_base = to_base_frame({corner}, Pose2(0.3, 0.0, M_PI / 2));
  ASSERT_EQ(in_base.size(), 1U);
  EXPECT_TRUE(in_base[0].position_m.isApprox(Eigen::Vector2d(0.3, 2.0), 1e-12));
  EXPECT_NEAR(in_base[0].covariance(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(in_base[0].covariance(1, 1), 0.04, 1e-12);
}

}  // namespace
}  // namespace laserslam

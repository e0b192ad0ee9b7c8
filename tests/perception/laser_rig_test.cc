// The transform chain map ← body ← gimbal ← laser against cases worked out by hand.
#include "laserslam/perception/laser_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

Eigen::Vector3d laser_point(double range_m, double angle_rad) {
  return {range_m * std::cos(angle_rad), range_m * std::sin(angle_rad), 0.0};
}

LaserRigOptions rig_at(double x, double y, double z) {
  LaserRigOptions rig;
  rig.gimbal_position_m = {x, y, z};
  return rig;
}

TEST(LaserRig, GimbalTiltIsRotationAboutYLookingDown) {
  const LaserRigOptions rig = rig_at(0.0, 0.0, 0.0);
  const Eigen::Matrix4d m = gimbal_from_laser(rig, deg_to_rad(30.0)).matrix();
  Eigen::Matrix4d expected;
  const double c = std::sqrt(3.0) / 2.0;
  expected << c, 0, 0.5, 0,  //
      0, 1, 0, 0,            //
      -0.5, 0, c, 0,         //
      0, 0, 0, 1;
  EXPECT_TRUE(m.isApprox(expected, 1e-12)) << m;
}

TEST(LaserRig, TiltedForwardBeamMeetsTheGroundWhereTrigonometrySays) {
  // Mower at (10, 20) facing north (yaw 90°); pivot 0.3 m ahead of the body origin and 0.5 m up;
  // tilt 30°. The forward beam drops 0.5 m after 1 m: it meets the ground 0.866 + 0.3 m north.
  const LaserRigOptions rig = rig_at(0.3, 0.0, 0.5);
  const Eigen::Isometry3d body =
      map_from_body({10.0, 20.0, 0.0}, Attitude{0.0, 0.0, deg_to_rad(90.0)});
  const Eigen::Isometry3d laser = map_from_laser(body, rig, deg_to_rad(30.0));
  const Eigen::Vector3d p = laser * laser_point(1.0, 0.0);
  EXPECT_NEAR(p.x(), 10.0, 1e-12);
  EXPECT_NEAR(p.y(), 20.0 + std::sqrt(3.0) / 2.0 + 0.3, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  // The laser origin is the pivot, turned with the body.
  EXPECT_TRUE(laser.translation().isApprox(Eigen::Vector3d(10.0, 20.3, 0.5), 1e-12));
}

TEST(LaserRig, LeftBeamOfARolledBodyPointsUp) {
  // Roll +90° (Rx) turns the body's y axis onto the map's z axis: the beam at +90° in the scan
  // plane goes straight up, and the pivot 0.5 m above the body origin ends up at y = -0.5.
  const LaserRigOptions rig = rig_at(0.0, 0.0, 0.5);
  const Eigen::Isometry3d body =
      map_from_body({0.0, 0.0, 0.0}, Attitude{deg_to_rad(90.0), 0.0, 0.0});
  const Eigen::Vector3d p = map_from_laser(body, rig, 0.0) * laser_point(2.0, deg_to_rad(90.0));
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.0, -0.5, 2.0), 1e-12)) << p.transpose();
}

TEST(LaserRig, BodyPitchAndGimbalTiltAdd) {
  // Pitch and tilt turn about parallel axes: 10° + 20° look down 30° in all.
  const LaserRigOptions rig = rig_at(0.0, 0.0, 0.0);
  const Eigen::Isometry3d body =
      map_from_body({0.0, 0.0, 0.0}, Attitude{0.0, deg_to_rad(10.0), 0.0});
  const Eigen::Vector3d p = map_from_laser(body, rig, deg_to_rad(20.0)) * laser_point(2.0, 0.0);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(std::sqrt(3.0), 0.0, -1.0), 1e-12)) << p.transpose();
}

TEST(LaserRig, AttitudeOrderIsYawAfterPitchAfterRoll) {
  // M = Rz(90°)·Ry(90°): the body's x axis goes to -z (pitched down first), y goes to -x.
  const Eigen::Matrix4d m =
      map_from_body({1.0, 2.0, 3.0}, Attitude{0.0, deg_to_rad(90.0), deg_to_rad(90.0)}).matrix();
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 1,  //
      0, 0, 1, 2,           //
      -1, 0, 0, 3,          //
      0, 0, 0, 1;
  EXPECT_TRUE(m.isApprox(expected, 1e-12)) << m;
}

TEST(LaserRig, LeverArmTurnsWithTheGimbal) {
  // A laser 0.1 m in front of the pivot: tilted 90° (straight down) it sits 0.1 m below it.
  LaserRigOptions rig = rig_at(0.0, 0.0, 1.0);
  rig.laser_offset_m = {0.1, 0.0, 0.0};
  const Eigen::Isometry3d laser =
      map_from_laser(Eigen::Isometry3d::Identity(), rig, deg_to_rad(90.0));
  EXPECT_TRUE(laser.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 0.9), 1e-12));
  EXPECT_LT((laser * laser_point(0.9, 0.0)).norm(), 1e-12);
}

TEST(LaserRig, RejectsMalformedOptions) {
  LaserRigOptions rig;
  rig.gimbal_position_m = {0.0, 0.5};
  EXPECT_THROW(rig.validate(), ConfigError);
  rig = LaserRigOptions{};
  rig.min_tilt_rad = 0.5;
  rig.max_tilt_rad = 0.1;
  EXPECT_THROW(rig.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

// Known poses from GPS + IMU: local metric frame, interpolation between samples taken at other
// rates than the scans, gaps.
#include "laserslam/perception/gps_imu_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {
namespace {

const GeodeticPoint kOrigin{48.0, 11.0, 500.0};

GpsFix fix_at(const LocalTangentPlane& plane, double t, const Eigen::Vector3d& enu,
              int quality = 4) {
  const GeodeticPoint p = plane.to_geodetic(enu);
  GpsFix fix;
  fix.timestamp_s = t;
  fix.latitude_deg = p.latitude_deg;
  fix.longitude_deg = p.longitude_deg;
  fix.altitude_m = p.altitude_m;
  fix.fix_quality = quality;
  return fix;
}

ImuSample imu_at(double t, const Attitude& attitude) {
  ImuSample sample;
  sample.timestamp_s = t;
  sample.orientation = attitude.quaternion();
  return sample;
}

// GPS at 5 Hz along x at 0.5 m/s; IMU at 50 Hz turning at 0.2 rad/s.
struct Streams {
  std::vector<GpsFix> fixes;
  std::vector<ImuSample> imu;
};

Streams moving_platform(const LocalTangentPlane& plane) {
  Streams streams;
  for (int i = 0; i <= 50; ++i) {
    const double t = 100.0 + 0.2 * i;
    streams.fixes.push_back(fix_at(plane, t, {0.5 * (t - 100.0), 1.0, 0.25}));
  }
  for (int i = 0; i <= 500; ++i) {
    const double t = 100.0 + 0.02 * i;
    streams.imu.push_back(imu_at(t, Attitude{0.01, -0.02, 0.2 * (t - 100.0)}));
  }
  return streams;
}

TEST(GpsImuTrajectory, InterpolatesBetweenSamplesAtTheScanTime) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams = moving_platform(plane);
  GpsImuPoseOptions options;
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, options, kOrigin);
  // t = 103.37 lies between fixes (103.2, 103.4) and IMU samples (103.36, 103.38).
  const BodyPoseQuery query = trajectory.body_pose_at(103.37);
  ASSERT_TRUE(query.map_from_body) << query.problem;
  EXPECT_NEAR(query.map_from_body->translation().x(), 0.5 * 3.37, 1e-6);
  EXPECT_NEAR(query.map_from_body->translation().y(), 1.0, 1e-6);
  EXPECT_NEAR(query.map_from_body->translation().z(), 0.0, 1e-12);  // on the ground plane
  const Attitude attitude = Attitude::from_matrix(query.map_from_body->linear());
  EXPECT_NEAR(attitude.yaw_rad, 0.2 * 3.37, 1e-6);
  EXPECT_NEAR(attitude.roll_rad, 0.01, 1e-6);
  EXPECT_NEAR(attitude.pitch_rad, -0.02, 1e-6);
}

TEST(GpsImuTrajectory, UsesGpsAltitudeWhenAsked) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams = moving_platform(plane);
  GpsImuPoseOptions options;
  options.use_gps_altitude = true;
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, options, kOrigin);
  EXPECT_NEAR(trajectory.body_pose_at(101.0).map_from_body->translation().z(), 0.25, 1e-6);
}

TEST(GpsImuTrajectory, DefaultOriginIsTheFirstValidFix) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams = moving_platform(plane);
  streams.fixes.front().fix_quality = 0;  // invalid: dropped
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, GpsImuPoseOptions{});
  EXPECT_NEAR(trajectory.body_pose_at(100.2).map_from_body->translation().x(), 0.0, 1e-6);
  EXPECT_NEAR(trajectory.body_pose_at(101.2).map_from_body->translation().x(), 0.5, 1e-6);
  EXPECT_EQ(trajectory.fix_count(), 50U);
}

TEST(GpsImuTrajectory, AntennaLeverArmIsTurnedWithTheBody) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams;
  for (int i = 0; i < 10; ++i) {
    streams.fixes.push_back(fix_at(plane, i * 0.2, {5.0, 5.0, 0.0}));
    streams.imu.push_back(imu_at(i * 0.2, Attitude{0.0, 0.0, deg_to_rad(90.0)}));
  }
  GpsImuPoseOptions options;
  options.gps_antenna_m = {0.4, 0.0, 0.8};  // 0.4 m ahead of the body origin
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, options, kOrigin);
  const auto pose = trajectory.body_pose_at(1.0).map_from_body;
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->translation().x(), 5.0, 1e-6);
  EXPECT_NEAR(pose->translation().y(), 4.6, 1e-6);  // facing north: the body is 0.4 m south
}

TEST(GpsImuTrajectory, GapsAndEndsGiveNoPoseWithAReason) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams = moving_platform(plane);
  // Remove the fixes in (104, 106): a 2.2 s gap from 104.0 to 106.2.
  std::erase_if(streams.fixes,
                [](const GpsFix& f) { return f.timestamp_s > 104.01 && f.timestamp_s < 106.1; });
  GpsImuPoseOptions options;
  options.max_gps_gap_s = 1.0;
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, options, kOrigin);
  const BodyPoseQuery in_gap = trajectory.body_pose_at(105.0);
  EXPECT_FALSE(in_gap.map_from_body);
  EXPECT_EQ(in_gap.problem,
            "in a gap of the GPS fixes from t=104.000 s to t=106.200 s (2.200 s > "
            "max_gps_gap_s 1.000 s)");
  EXPECT_TRUE(trajectory.body_pose_at(103.9).map_from_body);
  EXPECT_EQ(trajectory.body_pose_at(99.0).problem, "before the first GPS fix (t=100.000 s)");
  EXPECT_EQ(trajectory.body_pose_at(111.0).problem, "after the last GPS fix (t=110.000 s)");
  EXPECT_TRUE(trajectory.body_pose_at(110.04).map_from_body);  // within max_extrapolation_s
  const GpsImuTrajectory no_imu(streams.fixes, {}, options, kOrigin);
  EXPECT_EQ(no_imu.body_pose_at(101.0).problem, "no IMU orientation at all");
}

TEST(GpsImuTrajectory, MeanPoseAveragesAStandingPlatformsFixes) {
  const LocalTangentPlane plane(kOrigin);
  Streams streams;
  // Standing at (3, 4) for 4 s; the fixes alternate ±5 cm around it.
  for (int i = 0; i <= 20; ++i) {
    const double offset = (i % 2 == 0 ? 0.05 : -0.05);
    streams.fixes.push_back(fix_at(plane, 0.2 * i, {3.0 + offset, 4.0 - offset, 0.0}));
  }
  for (int i = 0; i <= 200; ++i) {
    const double wobble = (i % 2 == 0 ? 0.01 : -0.01);
    streams.imu.push_back(imu_at(0.02 * i, Attitude{wobble, 0.0, 1.0 + wobble}));
  }
  GpsImuTrajectory trajectory(streams.fixes, streams.imu, GpsImuPoseOptions{}, kOrigin);
  const auto mean = trajectory.mean_body_pose(0.1, 3.9).map_from_body;  // fixes 1..19
  ASSERT_TRUE(mean);
  // 19 fixes: ten at -5 cm and nine at +5 cm → mean offset -0.5/19 cm.
  EXPECT_NEAR(mean->translation().x(), 3.0 - 0.05 / 19.0, 1e-6);
  EXPECT_NEAR(mean->translation().y(), 4.0 + 0.05 / 19.0, 1e-6);
  EXPECT_NEAR(Attitude::from_matrix(mean->linear()).yaw_rad, 1.0, 1e-3);
  EXPECT_NEAR(trajectory.body_pose_at(0.2).map_from_body->translation().x(), 2.95, 1e-6);
}

TEST(GpsImuTrajectory, RejectsAbsurdOptions) {
  GpsImuPoseOptions options;
  options.max_gps_gap_s = 0.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options = GpsImuPoseOptions{};
  options.gps_antenna_m = {1.0};
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

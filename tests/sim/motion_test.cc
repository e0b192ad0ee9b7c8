// Paths, speed profiles, the walker, the mower: the motions every sensor samples.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"
#include "laserslam/sim/mower.h"
#include "laserslam/sim/path.h"
#include "laserslam/sim/walker.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;
using Eigen::Vector2d;

TEST(SmoothPath, RoundsCornersWithCurvatureThatRisesAndFallsSmoothly) {
  const double radius = 1.0;
  const SmoothPath path({{0, 0}, {10, 0}, {10, 10}}, radius);
  EXPECT_TRUE(path.position(0).isZero(1e-12));
  EXPECT_TRUE(path.position(path.length_m()).isApprox(Vector2d(10, 10), 1e-9));
  EXPECT_NEAR(path.heading(0.0), 0.0, 1e-12);
  EXPECT_NEAR(path.end_heading(), 0.5 * kPi, 1e-9);
  // The corner is cut: shorter than the 20 m polyline (by about half a metre).
  EXPECT_LT(path.length_m(), 19.7);
  EXPECT_GT(path.length_m(), 19.3);
  // Steps along the path are as long as the arc length between them (unit speed), the path
  // stays symmetric about the corner's bisector, and the curvature never exceeds 1 / radius.
  double s_prev = 0.0;
  double max_curvature = 0.0;
  for (double s = 0.01; s <= path.length_m(); s += 0.01) {
    EXPECT_NEAR((path.position(s) - path.position(s_prev)).norm(), s - s_prev, 1e-6);
    max_curvature =
        std::max(max_curvature, std::abs(path.heading(s) - path.heading(s_prev)) / (s - s_prev));
    s_prev = s;
  }
  EXPECT_LE(max_curvature, 1.0 / radius + 1e-6);
  EXPECT_GT(max_curvature, 0.95 / radius);
  const Vector2d mid = path.position(0.5 * path.length_m());
  EXPECT_NEAR(mid.x() - 10.0, -mid.y(), 1e-9);
}

TEST(SmoothPath, ShortSegmentsTightenTheTurn) {
  const SmoothPath wide({{0, 0}, {20, 0}, {20, 20}}, 5.0);
  const SmoothPath tight({{0, 0}, {1, 0}, {1, 1}}, 5.0);
  EXPECT_TRUE(tight.position(tight.length_m()).isApprox(Vector2d(1, 1), 1e-9));
  EXPECT_LT(tight.length_m(), 2.0);
  // The same shape, scaled: the 1 m corner uses at most half of each segment.
  EXPECT_NEAR((tight.position(0.5) - Vector2d(0.5, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_GT(wide.length_m(), 35.0);
}

TEST(SpeedProfile, StartsAndEndsAtRestAndCoversTheLength) {
  const SpeedProfile profile(10.0, 1.25, 1.0);
  EXPECT_NEAR(profile.duration_s(), 10.0 / 1.25 + 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(profile.distance(0.0), 0.0);
  EXPECT_DOUBLE_EQ(profile.distance(profile.duration_s()), 10.0);
  EXPECT_NEAR(profile.speed(1e-6), 0.0, 1e-6);
  EXPECT_NEAR(profile.speed(profile.duration_s() / 2), 1.25, 1e-12);
  // distance is the integral of speed
  double integral = 0.0;
  const double dt = 1e-4;
  for (double t = 0.5 * dt; t < profile.duration_s(); t += dt) integral += profile.speed(t) * dt;
  EXPECT_NEAR(integral, 10.0, 1e-4);
  const SpeedProfile short_walk(0.5, 1.25, 1.0);  // too short to reach 1.25 m/s
  EXPECT_NEAR(short_walk.cruise_speed_mps(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(short_walk.distance(short_walk.duration_s()), 0.5);
}

WalkerOptions steady_walker() {
  WalkerOptions options;
  options.speed_variation = 0.0;
  return options;
}

std::vector<WalkWaypoint> straight(double length) {
  return {{{0.0, 0.0}, false, 0.0}, {{length, 0.0}, false, 0.0}};
}

TEST(Walker, WalksAtItsSpeedWithTheHeadAtItsHeight) {
  const WalkerOptions options = steady_walker();
  const WalkerMotion walker(straight(24.0), options, make_rng(1, 5));
  EXPECT_NEAR(walker.path_length_m(), 24.0, 1e-12);
  // start pause + ramps + cruise + end pause
  EXPECT_NEAR(
      walker.end_time_s() - walker.start_time_s(),
      options.start_pause_s + 24.0 / options.speed_mps + options.ramp_time_s + options.end_pause_s,
      1e-9);
  const double mid = walker.start_time_s() + options.start_pause_s + 10.0;
  EXPECT_NEAR(walker.walking_speed(mid), 1.2, 1e-12);
  double min_z = 10.0;
  double max_z = 0.0;
  for (double t = mid; t < mid + 5.0; t += 0.005) {
    const double z = walker.base_pose(t).translation().z();
    min_z = std::min(min_z, z);
    max_z = std::max(max_z, z);
  }
  EXPECT_NEAR(0.5 * (min_z + max_z), options.head_height_m, 1e-3);
  EXPECT_NEAR(0.5 * (max_z - min_z), options.bob_amplitude_m, 1e-3);
  // Standing at the start: no bob, head at its height.
  EXPECT_NEAR(walker.base_pose(0.5).translation().z(), options.head_height_m, 1e-12);
}

TEST(Walker, HeadBobsOncePerStepAtTheStepFrequency) {
  const WalkerMotion walker(straight(30.0), steady_walker(), make_rng(1, 5));
  // Count upward zero crossings of the vertical acceleration over 10 s of cruising.
  const double t0 = 5.0;
  int crossings = 0;
  double previous = 0.0;
  double max_acceleration = 0.0;
  for (double t = t0; t < t0 + 10.0; t += 0.01) {
    const double a =
        frame_kinematics(walker, Eigen::Isometry3d::Identity(), t).acceleration_mps2.z();
    if (t > t0 && previous < 0.0 && a >= 0.0) ++crossings;
    previous = a;
    max_acceleration = std::max(max_acceleration, a);
  }
  EXPECT_NEAR(crossings, 18, 1);  // 1.8 Hz
  // Peak vertical acceleration A·(2πf)² = 0.02 · (2π · 1.8)² = 2.56 m/s².
  EXPECT_NEAR(max_acceleration, 0.02 * std::pow(2 * kPi * 1.8, 2), 0.1);
}

TEST(Walker, ViewIsKeptAlongTheWalkingDirection) {
  const WalkerOptions options = steady_walker();
  const std::vector<WalkWaypoint> route = {
      {{0, 0}, false, 0}, {{10, 0}, false, 0}, {{10, 10}, false, 0}};
  const WalkerMotion walker(route, options, make_rng(2, 5));
  for (double t = walker.start_time_s(); t < walker.end_time_s(); t += 0.1) {
    const double yaw = Attitude::from_matrix(walker.base_pose(t).linear()).yaw_rad;
    const double off = rad_to_deg(normalize_angle(yaw - walker.body_heading(t)));
    EXPECT_LT(std::abs(off), options.head_yaw_deg + options.gait_yaw_deg + 1e-9) << t;
  }
}

TEST(Walker, StrongHeadMotionReachesItsAmplitudes) {
  WalkerOptions options = steady_walker();
  options.head_yaw_deg = 25.0;
  options.head_pitch_deg = 15.0;
  options.head_roll_deg = 12.0;
  const WalkerMotion walker(straight(60.0), options, make_rng(3, 5));
  double yaw = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
  for (double t = walker.start_time_s(); t < walker.end_time_s(); t += 0.05) {
    const Attitude a = Attitude::from_matrix(walker.base_pose(t).linear());
    yaw = std::max(yaw, std::abs(rad_to_deg(normalize_angle(a.yaw_rad - walker.body_heading(t)))));
    pitch = std::max(pitch, std::abs(rad_to_deg(a.pitch_rad)));
    roll = std::max(roll, std::abs(rad_to_deg(a.roll_rad)));
  }
  // Sums of three sinusoids reach 70..100 % of the amplitude in a minute.
  EXPECT_GT(yaw, 0.6 * 25.0);
  EXPECT_LT(yaw, 25.0 + 2.0);
  EXPECT_GT(pitch, 0.6 * 15.0);
  EXPECT_GT(roll, 0.6 * 12.0);
}

TEST(Walker, StopsTurnOnTheSpotAndPause) {
  WalkerOptions options = steady_walker();
  options.look_around = true;
  // Out 5 m, stop with a 4 s pause, back (a 180° turn).
  const std::vector<WalkWaypoint> route = {
      {{0, 0}, false, 0}, {{5, 0}, true, 4.0}, {{0, 0}, false, 0}};
  const WalkerMotion walker(route, options, make_rng(4, 5));
  EXPECT_EQ(walker.legs(), 2U);
  EXPECT_NEAR(walker.path_length_m(), 10.0, 1e-12);
  const double arrive = options.start_pause_s + 5.0 / 1.2 + options.ramp_time_s;
  EXPECT_TRUE(walker.body_position(arrive + 2.0).isApprox(Vector2d(5, 0), 1e-12));
  EXPECT_NEAR(walker.walking_speed(arrive + 2.0), 0.0, 1e-12);
  // Looking around during the pause: the head turns well away from the body heading.
  double max_look = 0.0;
  for (double t = arrive; t < arrive + 4.0; t += 0.05) {
    const double yaw = Attitude::from_matrix(walker.base_pose(t).linear()).yaw_rad;
    max_look = std::max(max_look, std::abs(normalize_angle(yaw - walker.body_heading(t))));
  }
  EXPECT_GT(rad_to_deg(max_look), 30.0);
  EXPECT_NEAR(std::abs(normalize_angle(walker.body_heading(arrive + 4.1))), kPi, 1e-9);
}

TEST(Walker, PassTimesAreWhenTheBodyIsAtTheMarker) {
  const std::vector<WalkWaypoint> route = {
      {{0, 0}, false, 0}, {{8, 0}, true, 0.0}, {{0, 0}, false, 0}};
  const WalkerMotion walker(route, steady_walker(), make_rng(5, 5));
  const auto passes = walker.pass_times({3.0, 0.0}, 0.3);
  ASSERT_EQ(passes.size(), 2U);  // out and back
  for (const double t : passes)
    EXPECT_LT((walker.body_position(t) - Vector2d(3.0, 0.0)).norm(), 1e-4);
  EXPECT_TRUE(walker.pass_times({3.0, 2.0}, 0.3).empty());
}

TEST(Walker, ImuAttitudeIntegratedFromBodyRatesEqualsTheHeadAttitude) {
  // The IMU and the laser sit on the same head frame: integrating the body rates the IMU would
  // read (trapezoidal rule at 100 Hz) reproduces the attitude that the ray caster uses.
  WalkerOptions options = steady_walker();
  options.head_yaw_deg = 25.0;
  options.head_pitch_deg = 15.0;
  options.head_roll_deg = 12.0;
  const std::vector<WalkWaypoint> route = {
      {{0, 0}, false, 0}, {{10, 0}, false, 0}, {{10, 10}, true, 2.0}, {{0, 10}, false, 0}};
  const WalkerMotion walker(route, options, make_rng(6, 5));
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r = walker.base_pose(walker.start_time_s()).linear();
  const double dt = 0.01;
  Eigen::Vector3d w_prev =
      frame_kinematics(walker, identity, walker.start_time_s()).angular_velocity_radps;
  double worst = 0.0;
  for (double t = walker.start_time_s() + dt; t <= walker.end_time_s(); t += dt) {
    const Eigen::Vector3d w = frame_kinematics(walker, identity, t).angular_velocity_radps;
    const Eigen::Vector3d step = 0.5 * (w + w_prev) * dt;
    r = r * Eigen::AngleAxisd(step.norm(),
                              step.norm() > 0 ? step.normalized() : Eigen::Vector3d::UnitZ())
                .toRotationMatrix();
    w_prev = w;
    const Eigen::AngleAxisd error(r.transpose() * walker.base_pose(t).linear());
    worst = std::max(worst, std::abs(error.angle()));
  }
  EXPECT_LT(worst, deg_to_rad(0.2));
}

TEST(Walker, VerticalAccelerationIntegratesToTheHeadHeight) {
  const WalkerMotion walker(straight(20.0), steady_walker(), make_rng(7, 5));
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  double z = walker.base_pose(0.0).translation().z();
  double vz = 0.0;
  const double dt = 0.001;
  double worst = 0.0;
  for (double t = 0.0; t < walker.end_time_s(); t += dt) {
    const double a0 = frame_kinematics(walker, identity, t).acceleration_mps2.z();
    const double a1 = frame_kinematics(walker, identity, t + dt).acceleration_mps2.z();
    z += vz * dt + (2.0 * a0 + a1) / 6.0 * dt * dt;
    vz += 0.5 * (a0 + a1) * dt;
    worst = std::max(worst, std::abs(z - walker.base_pose(t + dt).translation().z()));
  }
  EXPECT_LT(worst, 0.002);
}

TEST(Mower, StopsAndScansLevelThenAtEachTiltStep) {
  MowerOptions options;
  const std::vector<Vector2d> points = {{0, 0}, {4, 0}, {4, 3}};
  const MowerMotion mower(points, options, 0.2);
  ASSERT_EQ(mower.scans().size(), 3U * 7U);
  EXPECT_NEAR(mower.path_length_m(), 7.0, 1e-12);
  for (std::size_t i = 0; i < mower.scans().size(); ++i) {
    const MowerScan& scan = mower.scans()[i];
    const std::size_t step = i % 7;
    EXPECT_EQ(scan.scan_point, i / 7);
    EXPECT_NEAR(rad_to_deg(scan.tilt_rad), 5.0 * static_cast<double>(step), 1e-9);
    // The gimbal holds the tilt and the mower stands on its scan point while it scans.
    EXPECT_NEAR(mower.gimbal_tilt_rad(scan.timestamp_s), scan.tilt_rad, 1e-12);
    EXPECT_NEAR(mower.gimbal_tilt_rad(scan.timestamp_s + 0.19), scan.tilt_rad, 1e-12);
    EXPECT_TRUE(
        mower.planar_pose(scan.timestamp_s).translation().isApprox(points[scan.scan_point], 1e-12));
    if (i > 0) {
      EXPECT_GT(scan.timestamp_s, mower.scans()[i - 1].timestamp_s);
    }
  }
  // Drives facing its direction of travel: towards (4, 3) it heads north.
  EXPECT_NEAR(mower.planar_pose(mower.scans()[14].timestamp_s).theta(), 0.5 * kPi, 1e-9);
  EXPECT_NEAR(mower.gimbal_tilt_rad(mower.end_time_s()), 0.0, 1e-12);
}

}  // namespace
}  // namespace laserslam

// IMU, GPS and wheel odometry models: what they read at rest and in motion, and their noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"
#include "laserslam/sim/gps_model.h"
#include "laserslam/sim/imu_model.h"
#include "laserslam/sim/odometry_model.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;

Kinematics at_rest(const Attitude& attitude) {
  Kinematics k;
  k.pose = make_transform({1, 2, 3}, attitude);
  return k;
}

TEST(ImuModel, ReadsGravityAtRestInTheSensorFrame) {
  ImuSimulator imu(ImuModelOptions{}.noiseless(), make_rng(1, 2));
  const ImuSample level = imu.sample(at_rest({}), 0.0);
  EXPECT_TRUE(level.linear_acceleration_mps2.isApprox(Eigen::Vector3d(0, 0, 9.80665), 1e-12));
  EXPECT_TRUE(level.angular_velocity_radps.isZero(1e-15));
  // Pitched 90° nose down: R = Ry(90°) maps the sensor's x axis to world -z, so the specific
  // force (0, 0, g) reads Rᵀ·(0, 0, g) = (-g, 0, 0): the x axis points down.
  const ImuSample pitched = imu.sample(at_rest({0.0, kPi / 2, 0.0}), 0.01);
  EXPECT_TRUE(pitched.linear_acceleration_mps2.isApprox(Eigen::Vector3d(-9.80665, 0, 0), 1e-9));
  const Attitude attitude{0.1, -0.2, 2.5};
  const ImuSample tilted = imu.sample(at_rest(attitude), 0.02);
  ASSERT_TRUE(tilted.orientation);
  EXPECT_TRUE(tilted.orientation->toRotationMatrix().isApprox(attitude.matrix(), 1e-12));
  // The magnetometer reads the world field in the sensor frame.
  EXPECT_TRUE(tilted.magnetic_field.isApprox(
      attitude.matrix().transpose() * Eigen::Vector3d(0, 0.21, -0.43), 1e-12));
}

TEST(ImuModel, AccelerationAndTurnRateAddUp) {
  ImuSimulator imu(ImuModelOptions{}.noiseless(), make_rng(1, 2));
  Kinematics k = at_rest({});
  k.acceleration_mps2 = {1.0, 0.0, 2.0};
  k.angular_velocity_radps = {0.0, 0.0, 0.5};
  const ImuSample sample = imu.sample(k, 0.0);
  EXPECT_TRUE(
      sample.linear_acceleration_mps2.isApprox(Eigen::Vector3d(1.0, 0.0, 2.0 + 9.80665), 1e-12));
  EXPECT_TRUE(sample.angular_velocity_radps.isApprox(Eigen::Vector3d(0, 0, 0.5), 1e-12));
}

TEST(ImuModel, NoiseBiasAndDriftHaveTheConfiguredSizes) {
  ImuModelOptions options;
  options.accel_noise_mps2 = 0.05;
  options.accel_bias_mps2 = 0.0;
  options.gyro_noise_radps = 0.01;
  options.gyro_bias_radps = 0.0;
  options.orientation_noise_deg = 0.0;
  options.yaw_random_walk_deg_per_sqrt_s = 0.0;
  options.yaw_drift_deg_per_min = 2.0;
  ImuSimulator imu(options, make_rng(9, 2));
  double sum = 0.0;
  double sum2 = 0.0;
  double gyro2 = 0.0;
  const int n = 20000;
  ImuSample last;
  for (int i = 0; i < n; ++i) {
    last = imu.sample(at_rest({}), 0.01 * i);
    const double e = last.linear_acceleration_mps2.x();
    sum += e;
    sum2 += e * e;
    gyro2 += last.angular_velocity_radps.z() * last.angular_velocity_radps.z();
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.002);
  EXPECT_NEAR(std::sqrt(gyro2 / n), 0.01, 0.0004);
  // 199.99 s at 2°/min: the fused yaw has drifted by 6.67°.
  const double yaw = Attitude::from_quaternion(*last.orientation).yaw_rad;
  EXPECT_NEAR(rad_to_deg(yaw), 2.0 * 199.99 / 60.0, 1e-6);
}

TEST(ImuModel, BiasesAreDrawnOncePerRunFromTheSeed) {
  ImuModelOptions options;
  options.gyro_bias_radps = 0.01;
  const ImuSimulator a(options, make_rng(5, 2));
  const ImuSimulator b(options, make_rng(5, 2));
  const ImuSimulator c(options, make_rng(6, 2));
  EXPECT_EQ(a.gyro_bias(), b.gyro_bias());
  EXPECT_NE(a.gyro_bias(), c.gyro_bias());
  EXPECT_GT(a.gyro_bias().norm(), 0.0);
}

TEST(GpsModel, FixesScatterAroundTheTruePositionInEastNorth) {
  GpsModelOptions options;
  options.horizontal_noise_m = 0.05;
  GpsSimulator gps(options, make_rng(2, 3));
  const Eigen::Vector3d truth(12.0, -7.0, 1.0);
  double se = 0.0;
  double sn = 0.0;
  double se2 = 0.0;
  double sn2 = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const GpsFix fix = gps.fix(truth, 0.2 * i);
    EXPECT_EQ(fix.fix_quality, 4);
    const Eigen::Vector3d enu =
        gps.plane().to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m});
    const Eigen::Vector3d e = enu - truth;
    se += e.x();
    sn += e.y();
    se2 += e.x() * e.x();
    sn2 += e.y() * e.y();
  }
  EXPECT_NEAR(se / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sn / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(se2 / n), 0.05, 0.003);
  EXPECT_NEAR(std::sqrt(sn2 / n), 0.05, 0.003);
}

TEST(GpsModel, OutliersComeAtTheirRateAndDistance) {
  GpsModelOptions options;
  options.horizontal_noise_m = 0.0;
  options.vertical_noise_m = 0.0;
  options.outlier_probability = 0.1;
  options.outlier_error_m = 4.0;
  GpsSimulator gps(options, make_rng(2, 3));
  int outliers = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const GpsFix fix = gps.fix({3, 4, 0}, i);
    const double error =
        (gps.plane().to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m}) -
         Eigen::Vector3d(3, 4, 0))
            .norm();
    if (error > 1.0) {
      ++outliers;
      EXPECT_NEAR(error, 4.0, 1e-6);
    } else {
      EXPECT_LT(error, 1e-6);
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(outliers), gps.outliers());
  EXPECT_NEAR(outliers / static_cast<double>(n), 0.1, 0.02);
}

TEST(OdometryModel, NoiselessOdometryIntegratesTheTrueMotion) {
  OdometryModelOptions options;
  options.translation_noise_m_per_sqrt_m = options.rotation_noise_rad_per_sqrt_m = 0.0;
  options.rotation_noise_rad_per_sqrt_rad = options.translation_scale_error =
      options.rotation_scale_error = 0.0;
  const Pose2 start(10, 5, 1.0);
  OdometrySimulator odometry(options, make_rng(1, 4), start);
  Odometry reading;
  for (int i = 1; i <= 100; ++i) {
    // A circle of radius 2 at 1 m/s.
    const double t = 0.1 * i;
    const Pose2 truth =
        start * Pose2(2.0 * std::sin(t / 2.0), 2.0 * (1.0 - std::cos(t / 2.0)), t / 2.0);
    reading = odometry.update(t, truth);
    EXPECT_TRUE(Pose2::between(start, truth).is_approx(reading.pose, 1e-9));
  }
  EXPECT_NEAR(reading.translational_velocity_mps, 1.0, 1e-3);
  EXPECT_NEAR(reading.rotational_velocity_radps, 0.5, 1e-9);
}

TEST(OdometryModel, ErrorSpreadGrowsWithTheSquareRootOfDistanceAtAnyRate) {
  OdometryModelOptions options;
  options.translation_noise_m_per_sqrt_m = 0.02;
  options.rotation_noise_rad_per_sqrt_m = 0.01;
  options.translation_scale_error = options.rotation_scale_error = 0.0;
  // Drive 4 m straight, read at 5 and at 50 steps: the spread after 4 m is 0.02·√4 = 4 cm in
  // distance and 0.01·√4 = 0.02 rad in heading either way.
  for (const int steps : {5, 50}) {
    double sum2 = 0.0;
    double heading2 = 0.0;
    const int runs = 2000;
    for (int run = 0; run < runs; ++run) {
      OdometrySimulator odometry(options, make_rng(static_cast<std::uint64_t>(run), 4), Pose2());
      Odometry reading;
      for (int i = 1; i <= steps; ++i)
        reading = odometry.update(i, Pose2(4.0 * i / steps, 0.0, 0.0));
      const double along = reading.pose.x() - 4.0;
      sum2 += along * along;
      heading2 += reading.pose.theta() * reading.pose.theta();
    }
    EXPECT_NEAR(std::sqrt(sum2 / runs), 0.04, 0.003) << steps << " steps";
    EXPECT_NEAR(std::sqrt(heading2 / runs), 0.02, 0.0015) << steps << " steps";
  }
}

TEST(OdometryModel, ScaleErrorsAreSystematic) {
  OdometryModelOptions options;
  options.translation_noise_m_per_sqrt_m = options.rotation_noise_rad_per_sqrt_m = 0.0;
  options.rotation_noise_rad_per_sqrt_rad = 0.0;
  options.translation_scale_error = 0.02;
  options.rotation_scale_error = -0.05;
  OdometrySimulator odometry(options, make_rng(1, 4), Pose2());
  odometry.update(1.0, Pose2(10.0, 0.0, 0.0));
  const Odometry turned = odometry.update(2.0, Pose2(10.0, 0.0, 1.0));
  EXPECT_NEAR(turned.pose.x(), 10.2, 1e-12);
  EXPECT_NEAR(turned.pose.theta(), 0.95, 1e-12);
}

}  // namespace
}  // namespace laserslam

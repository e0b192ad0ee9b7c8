#include "laserslam/perception/step_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"
#include "laserslam/geometry/attitude.h"
#include "laserslam/perception/step_odometry.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRate = 100.0;  // IMU samples per second

// An IMU sample for a head with attitude `attitude` and world-frame acceleration (0, 0, az):
// the specific force is R⁻¹ (a + g).
ImuSample sample(double t, const Attitude& attitude, double vertical_acceleration, Rng& rng,
                 double noise = 0.05) {
  ImuSample s;
  s.timestamp_s = t;
  const Eigen::Matrix3d r = attitude.matrix();
  const Eigen::Vector3d world(0.0, 0.0, 9.81 + vertical_acceleration);
  s.linear_acceleration_mps2 = r.transpose() * world;
  for (int i = 0; i < 3; ++i) s.linear_acceleration_mps2[i] += noise * standard_normal(rng);
  s.orientation = Eigen::Quaterniond(r);
  return s;
}

// Stands still for `stand_s`, then walks with head bob 2.5 m/s² at 1.8 steps/s.
struct Walk {
  double stand_s = 2.0;
  double walk_s = 10.0;
  double bob_mps2 = 2.5;
  double step_hz = 1.8;
};

double vertical_at(const Walk& walk, double t) {
  if (t < walk.stand_s) return 0.0;
  return walk.bob_mps2 * std::sin(2.0 * kPi * walk.step_hz * (t - walk.stand_s));
}

TEST(StepDetector, DetectsWalkingWithinHalfASecondOfItsStart) {
  Rng rng = make_rng(1, 0);
  const Walk walk;
  StepDetector detector{StepDetectorOptions{}};
  double detected_at = -1.0;
  for (int k = 0; k < static_cast<int>((walk.stand_s + walk.walk_s) * kRate); ++k) {
    const double t = k / kRate;
    detector.update(sample(t, Attitude{0, 0, 0.3}, vertical_at(walk, t), rng));
    if (t < walk.stand_s) {
      EXPECT_FALSE(detector.walking()) << t;
    } else if (detector.walking() && detected_at < 0.0) {
      detected_at = t;
    }
  }
  ASSERT_GE(detected_at, 0.0);
  EXPECT_LE(detected_at - walk.stand_s, 0.5);
  EXPECT_TRUE(detector.walking());
  // 10 s at 1.8 steps/s: 18 steps, give or take the first and the last.
  EXPECT_NEAR(static_cast<double>(detector.steps()), 18.0, 1.0);
}

TEST(StepDetector, NoWalkingWhileStandingWithHeadMotion) {
  // Looking around: yaw ±60° at 0.3 Hz, pitch ±20° at 0.5 Hz, roll ±10° at 0.7 Hz. The world-
  // frame vertical acceleration stays near zero because orientation is applied before removing
  // gravity.
  Rng rng = make_rng(2, 0);
  StepDetector detector{StepDetectorOptions{}};
  for (int k = 0; k < 20 * static_cast<int>(kRate); ++k) {
    const double t = k / kRate;
    const Attitude head{0.17 * std::sin(2 * kPi * 0.7 * t), 0.35 * std::sin(2 * kPi * 0.5 * t),
                        1.05 * std::sin(2 * kPi * 0.3 * t)};
    detector.update(sample(t, head, 0.0, rng));
    EXPECT_FALSE(detector.walking()) << t;
  }
  EXPECT_EQ(detector.steps(), 0U);
}

TEST(StepDetector, WithoutOrientationHeadTiltWouldLookLikeWalking) {
  // The same head motion with the orientation withheld: gravity leaks into the "vertical"
  // signal. This is why the detector needs the IMU's orientation.
  Rng rng = make_rng(2, 0);
  StepDetector detector{StepDetectorOptions{}};
  bool ever_walking = false;
  for (int k = 0; k < 20 * static_cast<int>(kRate); ++k) {
    const double t = k / kRate;
    const Attitude head{0.0, 0.6 * std::sin(2 * kPi * 0.5 * t), 0.0};
    ImuSample s = sample(t, head, 0.0, rng);
    s.orientation.reset();
    detector.update(s);
    ever_walking = ever_walking || detector.walking();
  }
  EXPECT_TRUE(ever_walking);
}

TEST(StepOdometry, FixedSpeedAlongImuHeading) {
  Rng rng = make_rng(3, 0);
  const Walk walk;
  StepOdometryOptions options;
  options.walking_speed_mps = 1.5;
  StepOdometry odometry(options);
  const double heading = 0.5;
  for (int k = 0; k <= static_cast<int>((walk.stand_s + walk.walk_s) * kRate); ++k) {
    const double t = k / kRate;
    odometry.update(sample(t, Attitude{0, 0, heading}, vertical_at(walk, t), rng));
  }
  // ~10 s of walking (less the detection delay) at 1.5 m/s along the heading.
  EXPECT_NEAR(odometry.distance_m(), 15.0, 0.75);
  EXPECT_NEAR(odometry.current().pose.theta(), heading, 1e-9);
  EXPECT_NEAR(std::atan2(odometry.current().pose.y(), odometry.current().pose.x()), heading, 1e-6);
}

TEST(StepOdometry, WeinbergStepLengthAfterCalibration) {
  Rng rng = make_rng(4, 0);
  const Walk walk;
  // Calibrate K on a walk of known length (18 steps of 0.7 m = 12.6 m), then walk again.
  StepDetector calibration{StepDetectorOptions{}};
  std::vector<Step> steps;
  for (int k = 0; k <= static_cast<int>((walk.stand_s + walk.walk_s) * kRate); ++k) {
    const double t = k / kRate;
    if (auto step = calibration.update(sample(t, Attitude{}, vertical_at(walk, t), rng))) {
      steps.push_back(*step);
    }
  }
  StepOdometryOptions options;
  options.mode = StepOdometryMode::kStepLength;
  options.weinberg_k = fit_weinberg_k(steps, 0.7 * static_cast<double>(steps.size()));
  StepOdometry odometry(options);
  Rng rng2 = make_rng(5, 0);
  for (int k = 0; k <= static_cast<int>((walk.stand_s + walk.walk_s) * kRate); ++k) {
    const double t = k / kRate;
    odometry.update(sample(t, Attitude{}, vertical_at(walk, t), rng2));
  }
  const double per_step =
      odometry.step_distance_m() / static_cast<double>(odometry.detector().steps());
  // Between steps the position runs on at the last step's speed, for at most one step.
  EXPECT_NEAR(odometry.distance_m(), odometry.step_distance_m(), 0.7);
  EXPECT_NEAR(per_step, 0.7, 0.03);
}

TEST(StepOdometry, TheStepThatStartsAWalkCountsAsHalfAStep) {
  // The first acceleration peak after standing ends the first half step: counted whole, the
  // start of every walk would overshoot by half a step.
  const Walk walk;
  const auto walked = [&](double fraction) {
    Rng rng = make_rng(6, 0);
    StepOdometryOptions options;
    options.mode = StepOdometryMode::kStepLength;
    options.weinberg_k = 0.44;
    options.first_step_fraction = fraction;
    StepOdometry odometry(options);
    std::optional<double> first_length;
    for (int k = 0; k <= static_cast<int>((walk.stand_s + walk.walk_s) * kRate); ++k) {
      const double t = k / kRate;
      odometry.update(sample(t, Attitude{}, vertical_at(walk, t), rng));
      if (odometry.last_step() && !first_length) {
        first_length = weinberg_step_length_m(odometry.last_step()->acceleration_range_mps2, 0.44);
      }
    }
    return std::pair{odometry.step_distance_m(), first_length.value_or(0.0)};
  };
  const auto [whole, first_step] = walked(1.0);
  const auto [half, unused] = walked(0.5);
  ASSERT_GT(first_step, 0.3);
  EXPECT_NEAR(whole - half, 0.5 * first_step, 1e-9);
  StepOdometryOptions bad;
  bad.first_step_fraction = 1.5;
  EXPECT_THROW(bad.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

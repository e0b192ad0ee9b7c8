// The laser models: data-sheet presets, noise statistics, no-returns.
#include "laserslam/sim/laser_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;

World ring_world(double radius) {
  // A closed 64-gon wall around the origin: every beam of a level laser at the centre hits it
  // at (almost) the same range.
  World world;
  for (int i = 0; i < 64; ++i) {
    const double a = 2.0 * kPi * i / 64.0;
    world.prisms.push_back(
        {"seg" + std::to_string(i),
         wall_footprint(
             radius * Eigen::Vector2d(std::cos(a), std::sin(a)),
             radius * Eigen::Vector2d(std::cos(a + 2 * kPi / 64), std::sin(a + 2 * kPi / 64)), 0.1),
         0.0, 3.0});
  }
  return world;
}

TEST(LaserModel, PresetsCarryTheDataSheetGeometry) {
  const auto urg = hokuyo_urg_04lx();
  EXPECT_EQ(urg.beams, 682);
  EXPECT_NEAR(urg.fov_deg(), 239.4, 0.1);  // "240°"
  EXPECT_NEAR(urg.angle_increment_deg, 0.3515625, 1e-12);
  EXPECT_DOUBLE_EQ(urg.range_max_m, 4.0);
  const auto lms200 = sick_lms200();
  EXPECT_EQ(lms200.beams, 361);
  EXPECT_DOUBLE_EQ(lms200.fov_deg(), 180.0);
  EXPECT_DOUBLE_EQ(lms200.range_max_m, 8.0);
  EXPECT_DOUBLE_EQ(lms200.range_noise_m, 0.01);
  const auto lms100 = sick_lms100();
  EXPECT_EQ(lms100.beams, 541);
  EXPECT_DOUBLE_EQ(lms100.fov_deg(), 270.0);
  EXPECT_DOUBLE_EQ(lms100.range_max_m, 18.0);
  for (const auto& name : laser_model_names()) EXPECT_EQ(laser_model_preset(name)->model, name);
  EXPECT_FALSE(laser_model_preset("velodyne"));
}

TEST(LaserModel, ScanGeometryMatchesTheOptions) {
  const LaserSimulator laser(sick_lms100());
  const RayCaster caster(ring_world(5.0));
  const LaserScan scan = laser.scan(caster, Eigen::Isometry3d::Identity(), 12.5, nullptr);
  EXPECT_EQ(scan.size(), 541U);
  EXPECT_DOUBLE_EQ(scan.timestamp_s, 12.5);
  EXPECT_NEAR(scan.angle_min_rad, -0.75 * kPi, 1e-12);
  EXPECT_NEAR(scan.angle_max_rad(), 0.75 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 18.0);
  EXPECT_EQ(scan.hit_count(), 541U);
  // The beam straight ahead (index 270) hits the ring's inner face near 4.95 m.
  EXPECT_NEAR(scan.ranges_m[270], 4.95, 0.05);
}

TEST(LaserModel, RangeNoiseHasTheConfiguredMeanAndSpread) {
  // 2000 scans of a wall at a fixed distance: mean error ~0, spread = sigma.
  LaserModelOptions options = sick_lms200();
  options.range_resolution_m = 0.0;
  options.max_incidence_deg = 90.0;
  const LaserSimulator laser(options);
  World world;
  world.prisms.push_back({"wall", rectangle_footprint({4.0, -50}, {4.2, 50}), 0.0, 2.0});
  const RayCaster caster(world);
  Rng rng = make_rng(3, 1);
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (int s = 0; s < 200; ++s) {
    const LaserScan scan = laser.scan(caster, Eigen::Isometry3d::Identity(), 0.0, &rng);
    for (std::size_t i = 150; i <= 210; ++i) {  // beams within ±15° of straight ahead
      const double truth = 4.0 / std::cos(scan.angle(i));
      const double error = scan.ranges_m[i] - truth;
      sum += error;
      sum2 += error * error;
      ++n;
    }
  }
  const double mean = sum / n;
  const double spread = std::sqrt(sum2 / n - mean * mean);
  // n = 12200: the mean is within 4 standard errors (4 · 0.01 / sqrt(n) = 0.36 mm).
  EXPECT_NEAR(mean, 0.0, 4e-4);
  EXPECT_NEAR(spread, 0.01, 0.0005);
}

TEST(LaserModel, NoiseGrowsWithRangeWhenConfigured) {
  LaserModelOptions options = hokuyo_urg_04lx();  // 10 mm + 0.5 % of range
  options.range_resolution_m = 0.0;
  const LaserSimulator laser(options);
  const RayCaster caster(ring_world(3.05));
  Rng rng = make_rng(4, 1);
  double sum2 = 0.0;
  int n = 0;
  for (int s = 0; s < 100; ++s) {
    const LaserScan exact = laser.scan(caster, Eigen::Isometry3d::Identity(), 0.0, nullptr);
    const LaserScan noisy = laser.scan(caster, Eigen::Isometry3d::Identity(), 0.0, &rng);
    for (std::size_t i = 0; i < noisy.size(); ++i) {
      const double e = noisy.ranges_m[i] - exact.ranges_m[i];
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01 + 0.005 * 3.0, 0.001);
}

TEST(LaserModel, NoReturnsReadExactlyRangeMax) {
  const LaserSimulator laser(hokuyo_urg_04lx());
  const RayCaster far(ring_world(10.0));  // beyond the URG's 4 m
  const LaserScan scan = laser.scan(far, Eigen::Isometry3d::Identity(), 0.0, nullptr);
  EXPECT_EQ(scan.hit_count(), 0U);
  for (const float r : scan.ranges_m) EXPECT_EQ(r, 4.0F);
  // A range_max that is no float still reads as a no-return.
  LaserModelOptions odd = hokuyo_urg_04lx();
  odd.range_max_m = 5.6;
  const LaserScan odd_scan =
      LaserSimulator(odd).scan(far, Eigen::Isometry3d::Identity(), 0.0, nullptr);
  EXPECT_EQ(odd_scan.hit_count(), 0U);
  EXPECT_GE(static_cast<double>(odd_scan.ranges_m[0]), 5.6);
}

TEST(LaserModel, GrazingBeamsReturnNothing) {
  World world;
  world.prisms.push_back({"wall", rectangle_footprint({-20.0, 1.0}, {20.0, 1.2}), 0.0, 2.0});
  LaserModelOptions options = sick_lms100();
  options.max_incidence_deg = 80.0;
  const LaserSimulator laser(options);
  const LaserScan scan = laser.scan(RayCaster(world), Eigen::Isometry3d::Identity(), 0.0, nullptr);
  // Beam at angle a hits the wall y = 1 at incidence |90° - a|: only a in [10°, 170°] return.
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = scan.angle(i);
    if (a <= 0.0 || a >= kPi) continue;
    const double incidence_deg = std::abs(90.0 - a * 180.0 / kPi);
    const double range = 1.0 / std::sin(a);
    if (range >= 18.0 || std::abs(incidence_deg - 80.0) < 0.3) continue;
    EXPECT_EQ(scan.is_hit(i), incidence_deg < 80.0) << "angle " << a * 180 / kPi;
  }
}

TEST(LaserModel, TooCloseReadsZeroAndRangesAreRounded) {
  LaserModelOptions options = sick_lms100();  // range_min 0.5 m
  const LaserSimulator laser(options);
  const LaserScan close =
      laser.scan(RayCaster(ring_world(0.3)), Eigen::Isometry3d::Identity(), 0.0, nullptr);
  for (const float r : close.ranges_m) EXPECT_EQ(r, 0.0F);
  const LaserScan scan =
      laser.scan(RayCaster(ring_world(3.0)), Eigen::Isometry3d::Identity(), 0.0, nullptr);
  for (const float r : scan.ranges_m) {
    EXPECT_NEAR(r * 1000.0, std::round(r * 1000.0), 1e-3);  // millimetres
  }
}

TEST(LaserModel, TiltedLaserPoseDrivesTheBeams) {
  // Laser 0.72 m up, pitched 30° down (gimbal): the centre beam hits the floor 1.247 m ahead.
  const LaserSimulator laser(sick_lms200());
  World world;
  world.prisms.push_back({"far", rectangle_footprint({50, 50}, {51, 51}), 0.0, 1.0});
  const RayCaster caster(world);
  const Eigen::Isometry3d pose =
      make_transform({0, 0, 0.72}, Attitude{0.0, 30.0 * kPi / 180.0, 0.0});
  const LaserScan scan = laser.scan(caster, pose, 0.0, nullptr);
  EXPECT_NEAR(scan.ranges_m[180] * std::cos(kPi / 6), 0.72 / std::tan(kPi / 6), 0.001);
  const RayHit hit = laser.beam_hit(caster, pose, 180);
  EXPECT_EQ(hit.surface, Surface::kFloor);
}

TEST(LaserModel, BadOptionsAreRejected) {
  LaserModelOptions options = sick_lms200();
  options.range_max_m = -1.0;
  EXPECT_THROW(LaserSimulator{options}, ConfigError);
  options = sick_lms200();
  options.beams = 2000;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

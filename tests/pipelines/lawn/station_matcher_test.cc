// The lawn's station matcher: ScanMatcher on point sets with station_matcher_options() (oriented
// normals, point-to-line ICP, a prior), recovering known offsets of a garden's walls and posts.
#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/random.h"
#include "laserslam/matching/scan_matcher.h"
#include "laserslam/pipelines/lawn/station_refinement.h"

namespace laserslam {
namespace {

// Points along an L of walls and two posts, seen with noise.
std::vector<Eigen::Vector2d> garden_points(std::uint64_t seed, double noise_m,
                                           double x_from = -4.0) {
  Rng rng = make_rng(seed, 0);
  std::vector<Eigen::Vector2d> points;
  for (double x = x_from; x <= 4.0; x += 0.02)
    points.emplace_back(x, 3.0 + noise_m * standard_normal(rng));
  for (double y = -2.0; y <= 3.0; y += 0.02)
    points.emplace_back(-4.0 + noise_m * standard_normal(rng), y);
  for (int k = 0; k < 20; ++k) {
    points.emplace_back(2.0 + 0.05 * std::cos(k * 0.3) + noise_m * standard_normal(rng),
                        -1.0 + 0.05 * std::sin(k * 0.3));
  }
  return points;
}

SensedPoints seen_from(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& sensor) {
  return {points, std::vector<Eigen::Vector2d>(points.size(), sensor)};
}

SensedPoints moved(const SensedPoints& set, const Pose2& pose) {
  SensedPoints out;
  for (const auto& p : set.points) out.points.push_back(pose * p);
  for (const auto& s : set.sensors) out.sensors.push_back(pose * s);
  return out;
}

const Eigen::Vector2d kOrigin(0.0, 0.0);

TEST(StationMatcher, IdentityWhenAlreadyAligned) {
  const ScanMatcher matcher(station_matcher_options());
  const ScanMatch match = matcher.match(seen_from(garden_points(1, 0.01), kOrigin),
                                        seen_from(garden_points(2, 0.01), kOrigin));
  ASSERT_TRUE(match.valid);
  EXPECT_LT(match.pose.translation().norm(), 0.003) << match.pose;
  EXPECT_LT(std::abs(match.pose.theta()), 0.001);
}

TEST(StationMatcher, RecoversAKnownOffset) {
  const ScanMatcher matcher(station_matcher_options());
  for (const Pose2& offset :
       {Pose2(0.3, -0.4, 0.02), Pose2(-0.7, 0.5, -0.03), Pose2(0.05, 0.02, 0.0)}) {
    // The scan is the map seen from a pose off by `offset`: correcting it undoes the offset.
    const auto scan = moved(seen_from(garden_points(3, 0.01, -1.0), kOrigin), offset.inverse());
    const ScanMatch match = matcher.match(seen_from(garden_points(4, 0.01), kOrigin), scan);
    ASSERT_TRUE(match.valid) << offset;
    EXPECT_LT((match.pose.translation() - offset.translation()).norm(), 0.005)
        << offset << " got " << match.pose;
    EXPECT_LT(std::abs(match.pose.theta() - offset.theta()), 0.001) << offset;
  }
}

TEST(StationMatcher, RefusesAScanWithNothingInCommon) {
  const ScanMatcher matcher(station_matcher_options());
  std::vector<Eigen::Vector2d> far;
  for (double x = 0; x < 2; x += 0.02) far.emplace_back(x + 20.0, 20.0);
  EXPECT_FALSE(
      matcher.match(seen_from(garden_points(5, 0.01), kOrigin), seen_from(far, {20, 18})).valid);
}

TEST(StationMatcher, NeverTakesTheFarFaceOfAThinObjectForTheNearOne) {
  // The map saw a 35 cm deep table from the south; the scan sees it from the north, 35 cm
  // further on, plus a hedge that fixes only x. Without oriented normals the best overlap would
  // pull the scan 35 cm south onto the wrong face.
  Rng rng = make_rng(9, 0);
  const auto line = [&](Eigen::Vector2d a, Eigen::Vector2d b, double step) {
    std::vector<Eigen::Vector2d> points;
    const double length = (b - a).norm();
    for (double t = 0.0; t <= length; t += step)
      points.push_back(a + t / length * (b - a) +
                       0.01 * standard_normal(rng) * Eigen::Vector2d(0, 1));
    return points;
  };
  SensedPoints map = seen_from(line({-0.5, 0.0}, {0.5, 0.0}, 0.01), {0.0, -2.0});
  for (const auto& p : line({-3.0, -3.0}, {-3.0, 3.0}, 0.02)) {
    map.points.push_back(p);
    map.sensors.emplace_back(0.0, -2.0);
  }
  SensedPoints scan = seen_from(line({-0.5, 0.35}, {0.5, 0.35}, 0.01), {0.0, 2.0});
  for (const auto& p : line({-3.0, -1.0}, {-3.0, 3.0}, 0.02)) {
    scan.points.push_back(p);
    scan.sensors.emplace_back(0.0, 2.0);
  }
  const ScanMatch match = ScanMatcher(station_matcher_options()).match(map, scan);
  EXPECT_LT(std::abs(match.pose.y()), 0.02) << match.pose;
}

}  // namespace
}  // namespace laserslam

// Curvature scale space on polylines: exact Gaussian-smoothed derivatives, curvature of known
// curves, and corners selected at the coarse scale and placed at the fine scale.
#include "laserslam/landmarks/curvature_scale_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"

namespace laserslam {
namespace {

std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, int n) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) points.push_back(from + (to - from) * (i / double(n - 1)));
  return points;
}

// Two straight sides meeting at `corner`, `n` points each (the corner point once).
std::vector<Eigen::Vector2d> l_shape(double turn_rad, int n, double spacing_m) {
  std::vector<Eigen::Vector2d> points;
  for (int i = -n; i <= 0; ++i) points.emplace_back(i * spacing_m, 0.0);
  const Eigen::Vector2d direction(std::cos(turn_rad), std::sin(turn_rad));
  for (int i = 1; i <= n; ++i) points.push_back(i * spacing_m * direction);
  return points;
}

TEST(SmoothedCurve, StraightLineHasUnitTangentAndNoCurvature) {
  const SmoothedCurve curve(line({0, 0}, {3, 4}, 30));
  EXPECT_NEAR(curve.length_m(), 5.0, 1e-12);
  for (double s : {0.0, 1.3, 2.5, 5.0, 7.0}) {
    EXPECT_TRUE(curve.first_derivative(s, 0.3).isApprox(Eigen::Vector2d(0.6, 0.8), 1e-9));
    EXPECT_NEAR(curve.curvature(s, 0.3), 0.0, 1e-9);
  }
}

TEST(SmoothedCurve, CircleCurvatureIsInverseRadius) {
  // A finely sampled circle of radius 2 m, counter-clockwise: κ = +1/2, clockwise: −1/2.
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 2000; ++i) {
    const double a = std::numbers::pi * i / 2000.0;
    points.emplace_back(2.0 * std::cos(a), 2.0 * std::sin(a));
  }
  const SmoothedCurve ccw(points);
  EXPECT_NEAR(ccw.curvature(ccw.length_m() / 2.0, 0.05), 0.5, 1e-3);
  std::reverse(points.begin(), points.end());
  const SmoothedCurve cw(points);
  EXPECT_NEAR(cw.curvature(cw.length_m() / 2.0, 0.05), -0.5, 1e-3);
}

TEST(SmoothedCurve, CornerCurvaturePeaksAtTheVertexAndTurnsByTheCornerAngle) {
  const SmoothedCurve curve(l_shape(std::numbers::pi / 2.0, 40, 0.05));
  const double corner_s = 2.0;
  const double sigma = 0.1;
  EXPECT_GT(curve.curvature(corner_s, sigma), curve.curvature(corner_s - 0.05, sigma));
  EXPECT_GT(curve.curvature(corner_s, sigma), curve.curvature(corner_s + 0.05, sigma));
  EXPECT_NEAR(curve.turning_angle(corner_s, 4.0 * sigma, sigma), std::numbers::pi / 2.0, 1e-3);
  // Far from the corner the smoothed curve is straight again.
  EXPECT_NEAR(curve.curvature(0.5, sigma), 0.0, 1e-6);
  // Coarser scales spread the bend: lower peak curvature, same total turn.
  EXPECT_LT(curve.curvature(corner_s, 2.0 * sigma), curve.curvature(corner_s, sigma));
}

TEST(SmoothedCurve, EndsAreExtendedStraight) {
  const SmoothedCurve curve(l_shape(1.0, 10, 0.05));
  EXPECT_NEAR(curve.curvature(-1.0, 0.05), 0.0, 1e-9);
  EXPECT_NEAR(curve.curvature(curve.length_m() + 1.0, 0.05), 0.0, 1e-9);
}

TEST(SmoothedCurve, DuplicatePointsAreDropped) {
  const SmoothedCurve curve({{0, 0}, {0, 0}, {1, 0}, {1, 0}, {2, 0}});
  EXPECT_EQ(curve.size(), 3U);
  EXPECT_EQ(curve.source_index(1), 2U);
  EXPECT_NEAR(curve.length_m(), 2.0, 1e-12);
}

TEST(FindCssCorners, FindsTheCornerOfAnLShapeWithItsSign) {
  CurvatureScaleSpaceOptions options;
  auto left = find_css_corners(l_shape(std::numbers::pi / 2.0, 30, 0.05), options);
  ASSERT_EQ(left.size(), 1U);
  EXPECT_EQ(left[0].index, 30U);
  EXPECT_NEAR(left[0].turning_angle_rad, std::numbers::pi / 2.0, 0.05);
  auto right = find_css_corners(l_shape(-std::numbers::pi / 3.0, 30, 0.05), options);
  ASSERT_EQ(right.size(), 1U);
  EXPECT_EQ(right[0].index, 30U);
  EXPECT_LT(right[0].turning_angle_rad, 0.0);
}

TEST(FindCssCorners, ShallowBendsAndNoisyStraightWallsAreNoCorners) {
  CurvatureScaleSpaceOptions options;  // 35° minimum
  EXPECT_TRUE(find_css_corners(l_shape(0.3, 30, 0.05), options).empty());
  Rng rng = make_rng(7, 0);
  for (int trial = 0; trial < 50; ++trial) {
    auto points = line({5, -3}, {5, 3}, 140);
    for (auto& p : points) p.x() += 0.01 * standard_normal(rng);  // 1 cm range noise
    EXPECT_TRUE(find_css_corners(points, options).empty()) << "trial " << trial;
  }
}

TEST(FindCssCorners, ShortContoursHoldNoCorner) {
  CurvatureScaleSpaceOptions options;
  EXPECT_TRUE(find_css_corners(l_shape(std::numbers::pi / 2.0, 2, 0.05), options).empty());
  EXPECT_TRUE(find_css_corners({}, options).empty());
}

TEST(FindCssCorners, TwoCornersOfAStepAreSeparate) {
  // A step: along x, up 1 m, along x again (corners 1 m apart on the path).
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 20; ++i) points.emplace_back(i * 0.05, 0.0);
  for (int i = 1; i <= 20; ++i) points.emplace_back(1.0, i * 0.05);
  for (int i = 1; i <= 20; ++i) points.emplace_back(1.0 + i * 0.05, 1.0);
  const auto corners = find_css_corners(points, CurvatureScaleSpaceOptions{});
  ASSERT_EQ(corners.size(), 2U);
  EXPECT_EQ(corners[0].index, 20U);
  EXPECT_GT(corners[0].turning_angle_rad, 0.0);
  EXPECT_EQ(corners[1].index, 40U);
  EXPECT_LT(corners[1].turning_angle_rad, 0.0);
}

TEST(FindCssCorners, FineScaleLocalisesBetterThanTheCoarseScale) {
  // A 0.6 m deep recess in a 30 m wall. Scales are fractions of the path length, so the
  // selection scale is 1.05e-2 · 31 m = 0.32 m and the recess's two opposite bends, 2σ apart,
  // push each other's coarse extremum about a beam outwards; tracked down the scales they return
  // to the true corners.
  CurvatureScaleSpaceOptions options;
  Rng rng = make_rng(11, 0);
  const int side = 333;  // beams per 15 m side at 4.5 cm
  const int depth = 12;  // beams across the recess at 5 cm
  double coarse_error = 0.0;
  double fine_error = 0.0;
  int found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i <= side; ++i) points.emplace_back(i * 0.045, 0.0);
    for (int i = 1; i <= depth; ++i) points.emplace_back(side * 0.045, i * 0.05);
    for (int i = 1; i <= side; ++i) points.emplace_back((side + i) * 0.045, depth * 0.05);
    for (auto& p : points) p += 0.005 * Eigen::Vector2d(standard_normal(rng), standard_normal(rng));
    const auto corners = find_css_corners(points, options);
    if (corners.size() != 2) continue;
    ++found;
    coarse_error += std::abs(double(corners[0].coarse_index) - side) +
                    std::abs(double(corners[1].coarse_index) - side - depth);
    fine_error += std::abs(double(corners[0].index) - side) +
                  std::abs(double(corners[1].index) - side - depth);
  }
  ASSERT_GE(found, 38);
  coarse_error /= 2.0 * found;
  fine_error /= 2.0 * found;
  EXPECT_GT(coarse_error, 0.5) << "beams off at the coarse scale";
  EXPECT_LT(fine_error, 0.1) << "beams off at the fine scale";
}

TEST(FindCssCorners, IsolatedNoisyCornerStaysWithinABeam) {
  CurvatureScaleSpaceOptions options;
  Rng rng = make_rng(12, 0);
  int within_one = 0;
  for (int trial = 0; trial < 100; ++trial) {
    auto points = l_shape(std::numbers::pi / 2.0, 30, 0.045);
    for (auto& p : points) p += 0.01 * Eigen::Vector2d(standard_normal(rng), standard_normal(rng));
    const auto corners = find_css_corners(points, options);
    within_one += corners.size() == 1 && std::abs(double(corners[0].index) - 30.0) <= 1.0 ? 1 : 0;
  }
  EXPECT_GE(within_one, 97);
}

TEST(CurvatureScaleSpaceOptions, RejectsAbsurdValues) {
  CurvatureScaleSpaceOptions options;
  options.sigma_min_normalized = 0.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.sigma_max_normalized = 1e-4;  // below the minimum
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.sigma_step_normalized = 1e-9;
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.min_corner_angle_deg = 200.0;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

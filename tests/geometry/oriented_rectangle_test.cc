#include "laserslam/geometry/oriented_rectangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/random.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/convex_hull.h"

namespace laserslam {
namespace {

// Points spread over a rectangle (boundary and interior) of known size, pose and seed.
std::vector<Eigen::Vector2d> rectangle_points(const OrientedRectangle& r, int count,
                                              std::uint64_t seed) {
  Rng rng = make_rng(seed, 0);
  std::vector<Eigen::Vector2d> points;
  for (const auto& corner : r.corners()) points.push_back(corner);
  for (int i = 0; i < count; ++i) {
    const double a = (uniform01(rng) - 0.5) * r.length_m;
    const double b = (uniform01(rng) - 0.5) * r.width_m;
    points.push_back(r.center_m + a * r.length_axis() + b * r.width_axis());
  }
  return points;
}

TEST(ConvexHull, SquareWithInteriorAndCollinearPoints) {
  const std::vector<Eigen::Vector2d> points = {{0, 0},     {1, 0},     {0.5, 0}, {1, 1}, {0, 1},
                                               {0.5, 0.5}, {0.2, 0.7}, {1, 0.5}, {0, 0}};
  const Polygon2 hull = convex_hull(points);
  ASSERT_EQ(hull.size(), 4U);                          // collinear and repeated points dropped
  EXPECT_NEAR(signed_polygon_area(hull), 1.0, 1e-12);  // counter-clockwise: positive
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({{1, 2}}).size(), 1U);
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).size(), 2U);
}

TEST(MinAreaRectangle, RecoversRotatedRectanglesExactly) {
  for (const double angle_deg : {0.0, 17.0, 45.0, 89.0, -63.0, 90.0}) {
    OrientedRectangle truth =
        make_oriented_rectangle({3.0, -2.0}, 2.28, 1.03, deg_to_rad(angle_deg));
    const Polygon2 hull = convex_hull(rectangle_points(truth, 300, 7));
    const OrientedRectangle found = min_area_rectangle(hull);
    EXPECT_NEAR(found.length_m, 2.28, 1e-9) << angle_deg;
    EXPECT_NEAR(found.width_m, 1.03, 1e-9) << angle_deg;
    EXPECT_NEAR((found.center_m - truth.center_m).norm(), 0.0, 1e-9) << angle_deg;
    EXPECT_NEAR(std::abs(std::remainder(found.angle_rad - truth.angle_rad, std::numbers::pi)), 0.0,
                1e-9)
        << angle_deg;
  }
}

TEST(MinAreaRectangle, IsNoLargerThanTheAxisAlignedBoxAndEnclosesEveryPoint) {
  Rng rng = make_rng(11, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 40; ++i)
      points.emplace_back(standard_normal(rng), 0.3 * standard_normal(rng));
    const Polygon2 hull = convex_hull(points);
    const OrientedRectangle rectangle = min_area_rectangle(hull);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const auto& p : points) {
      min_x = std::min(min_x, p.x());
      max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y());
      max_y = std::max(max_y, p.y());
      EXPECT_TRUE(rectangle.contains(p, 1e-9));
    }
    EXPECT_LE(rectangle.area_m2(), (max_x - min_x) * (max_y - min_y) + 1e-9);
    // Brute force over hull edge directions gives the same optimum.
    double best = 1e18;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d u = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
      const Eigen::Vector2d v(-u.y(), u.x());
      double a0 = 1e9, a1 = -1e9, b0 = 1e9, b1 = -1e9;
      for (const auto& p : hull) {
        a0 = std::min(a0, u.dot(p));
        a1 = std::max(a1, u.dot(p));
        b0 = std::min(b0, v.dot(p));
        b1 = std::max(b1, v.dot(p));
      }
      best = std::min(best, (a1 - a0) * (b1 - b0));
    }
    EXPECT_NEAR(rectangle.area_m2(), best, 1e-9);
  }
}

TEST(OrientedRectangle, NormalisesLengthAndAngle) {
  const OrientedRectangle r = make_oriented_rectangle({0, 0}, 0.35, 1.05, deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(r.length_m, 1.05);
  EXPECT_DOUBLE_EQ(r.width_m, 0.35);
  EXPECT_NEAR(rad_to_deg(r.angle_rad), -80.0, 1e-9);
  const OrientedRectangle turned = make_oriented_rectangle({0, 0}, 2.0, 1.0, deg_to_rad(170.0));
  EXPECT_NEAR(rad_to_deg(turned.angle_rad), -10.0, 1e-9);
}

}  // namespace
}  // namespace laserslam

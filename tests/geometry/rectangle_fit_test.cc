#include "laserslam/geometry/rectangle_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/random.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/convex_hull.h"

namespace laserslam {
namespace {

// Points along the outline of `truth` with Gaussian noise across each side, like laser hits on
// a box's faces; `sides` selects which sides carry points.
std::vector<Eigen::Vector2d> outline_points(const OrientedRectangle& truth, double noise_m,
                                            int per_side, std::uint64_t seed,
                                            std::array<bool, 4> sides = {true, true, true, true}) {
  Rng rng = make_rng(seed, 3);
  const auto corners = truth.corners();
  std::vector<Eigen::Vector2d> points;
  for (int s = 0; s < 4; ++s) {
    // Corner s to s+1 runs along side 3, 0, 1, 2 of the fit's numbering.
    if (!sides[(s + 3) % 4]) continue;
    const Eigen::Vector2d a = corners[s];
    const Eigen::Vector2d b = corners[(s + 1) % 4];
    const Eigen::Vector2d along = (b - a).normalized();
    const Eigen::Vector2d outward(along.y(), -along.x());
    for (int i = 0; i < per_side; ++i) {
      const double t = uniform01(rng);
      points.push_back(a + t * (b - a) + noise_m * standard_normal(rng) * outward);
    }
  }
  return points;
}

RectangleFit fit_from_points(const std::vector<Eigen::Vector2d>& points) {
  return fit_rectangle(points, min_area_rectangle(convex_hull(points)));
}

TEST(RectangleFit, ExactOutlineGivesExactRectangle) {
  const OrientedRectangle truth = make_oriented_rectangle({1.0, 2.0}, 2.28, 1.03, 0.4);
  const RectangleFit fit = fit_from_points(outline_points(truth, 0.0, 60, 1));
  EXPECT_NEAR(fit.rectangle.length_m, 2.28, 1e-9);
  EXPECT_NEAR(fit.rectangle.width_m, 1.03, 1e-9);
  EXPECT_NEAR(fit.rectangle.angle_rad, 0.4, 1e-9);
  EXPECT_TRUE(fit.length_fitted);
  EXPECT_TRUE(fit.width_fitted);
  EXPECT_LT(fit.rms_residual_m, 1e-9);
}

TEST(RectangleFit, NoisyOutlineBeatsThePointExtentsByFar) {
  // 10 mm noise across the faces: extents (the hull's rectangle) grow by about two to three
  // sigma per side; the least-squares sides stay within a few millimetres.
  const OrientedRectangle truth = make_oriented_rectangle({-4.0, 7.0}, 1.05, 0.35, deg_to_rad(-30));
  double worst_fit = 0.0;
  double smallest_hull_error = 1e9;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto points = outline_points(truth, 0.010, 150, seed);
    const OrientedRectangle hull_rectangle = min_area_rectangle(convex_hull(points));
    const RectangleFit fit = fit_rectangle(points, hull_rectangle);
    worst_fit = std::max({worst_fit, std::abs(fit.rectangle.length_m - 1.05),
                          std::abs(fit.rectangle.width_m - 0.35)});
    smallest_hull_error = std::min(smallest_hull_error, hull_rectangle.length_m - 1.05);
    EXPECT_NEAR(fit.rms_residual_m, 0.010, 0.003) << seed;
  }
  EXPECT_LT(worst_fit, 0.004);
  EXPECT_GT(smallest_hull_error, 0.02);
}

TEST(RectangleFit, InteriorPointsAwayFromTheSidesDoNotBias) {
  const OrientedRectangle truth = make_oriented_rectangle({0.0, 0.0}, 2.0, 1.0, 0.0);
  auto points = outline_points(truth, 0.005, 100, 4);
  for (int i = 0; i < 200; ++i) points.emplace_back(-0.8 + 0.008 * i, 0.3 * std::sin(i * 0.1));
  const RectangleFit fit = fit_from_points(points);
  EXPECT_NEAR(fit.rectangle.length_m, 2.0, 0.003);
  EXPECT_NEAR(fit.rectangle.width_m, 1.0, 0.003);
}

TEST(RectangleFit, AFewStrayPointsBeyondAFaceDoNotPlaceIt) {
  // A misregistered scan's few points 12 cm beyond one end of a table and 20 cm beyond one long
  // side of a bed: starting at the hull's rectangle, those sides would gate away their own faces
  // (the faces lie farther from them than the 10 cm gate) and be fitted to the strays.
  struct Case {
    OrientedRectangle truth;
    Eigen::Vector2d stray_offset;  // in the rectangle's (length, width) axes
    int strays;
  };
  const std::vector<Case> cases = {
      {make_oriented_rectangle({6.0, 7.0}, 1.05, 0.35, deg_to_rad(90)), {0.525 + 0.12, 0.0}, 1},
      {make_oriented_rectangle({11.0, 5.0}, 2.28, 1.03, deg_to_rad(45)), {0.0, 0.515 + 0.2}, 9}};
  for (const Case& c : cases) {
    std::vector<Eigen::Vector2d> points = outline_points(c.truth, 0.005, 90, 4);
    for (int k = 0; k < c.strays; ++k) {
      const double t = 0.02 * (k - c.strays / 2);
      points.push_back(c.truth.center_m + (c.stray_offset.x() + t) * c.truth.length_axis() +
                       (c.stray_offset.y() + t) * c.truth.width_axis());
    }
    const RectangleFit fit = fit_from_points(points);
    EXPECT_NEAR(fit.rectangle.length_m, c.truth.length_m, 0.01) << c.truth.length_m;
    EXPECT_NEAR(fit.rectangle.width_m, c.truth.width_m, 0.01) << c.truth.length_m;
    RectangleFitOptions plain;
    plain.robust_start = false;
    const RectangleFit naive =
        fit_rectangle(points, min_area_rectangle(convex_hull(points)), plain);
    EXPECT_GT(std::max(std::abs(naive.rectangle.length_m - c.truth.length_m),
                       std::abs(naive.rectangle.width_m - c.truth.width_m)),
              0.05)
        << "the case no longer shows the failure it guards against";
  }
}

TEST(RectangleFit, ReportsASideWithoutPointsAsNotFitted) {
  const OrientedRectangle truth = make_oriented_rectangle({0.0, 0.0}, 2.0, 1.0, 0.2);
  // Side 1 (at +width/2) carries no points: the width is only bounded by the other points.
  const auto points = outline_points(truth, 0.0, 80, 5, {true, false, true, true});
  const RectangleFit fit = fit_from_points(points);
  EXPECT_TRUE(fit.length_fitted);
  EXPECT_FALSE(fit.width_fitted);
  EXPECT_NEAR(fit.rectangle.length_m, 2.0, 1e-9);
  // The unfitted side sits at the outermost point of the two short sides.
  EXPECT_LE(fit.rectangle.width_m, 1.0 + 1e-9);
  EXPECT_GT(fit.rectangle.width_m, 0.95);
}

TEST(RectangleFit, SidePointsFollowTheOutputRectangle) {
  // Points on the long sides only; whatever the internal axis order, side_points[1] and [3]
  // (across the width) must be the populated ones.
  const OrientedRectangle truth = make_oriented_rectangle({0.0, 0.0}, 3.0, 1.0, 2.0);
  const auto points = outline_points(truth, 0.0, 50, 6, {false, true, false, true});
  const RectangleFit fit = fit_from_points(points);
  EXPECT_GE(fit.side_points[1], 45U);
  EXPECT_GE(fit.side_points[3], 45U);
  EXPECT_TRUE(fit.width_fitted);
}

}  // namespace
}  // namespace laserslam

// Landmark extraction on synthetic LMS100 scans (270°, 0.5°, 18 m, 1 cm range noise): detection
// rate and position error of corners and poles against the known geometry.
#include "laserslam/landmarks/landmark_extractor.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "support/synthetic_scene.h"

namespace laserslam {
namespace {

using testing::LaserSpec;
using testing::SyntheticScene;

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

struct Trial {
  SyntheticScene world;
  Eigen::Vector2d truth;
};

// A corner of two 2 m walls at `range` from the laser (at the origin, looking along +x), at a
// random bearing and orientation from which both walls are seen at an incidence below 65° (a
// wall seen more grazing returns scattered single points, no contour). Convex corners point at
// the laser (a building corner), concave ones open towards it (a room corner).
Trial corner_trial(Rng& rng, double range_m, bool convex, double interior_deg) {
  Trial trial;
  const double bearing = deg_to_rad(-100.0 + 200.0 * uniform01(rng));
  trial.truth = range_m * unit(bearing);
  const double half = deg_to_rad(interior_deg) / 2.0;
  // Wall directions are bisector ± half; relative to the view ray they are twist ± half, and the
  // incidence is 90° − |twist ∓ half| for the wall turned towards the ray, which must face it.
  const double max_twist = std::max(
      0.0, std::min(half - deg_to_rad(25.0), std::numbers::pi / 2.0 - half - deg_to_rad(10.0)));
  const double twist = max_twist * (2.0 * uniform01(rng) - 1.0);
  const double bisector = (convex ? bearing : bearing + std::numbers::pi) + twist;
  trial.world.add_segment(trial.truth, trial.truth + 2.0 * unit(bisector + half));
  trial.world.add_segment(trial.truth, trial.truth + 2.0 * unit(bisector - half));
  return trial;
}

struct Score {
  int trials = 0;
  int detected = 0;          // a landmark of the right kind within 0.3 m
  int within_tolerance = 0;  // ... and within the tolerance
  int false_positives = 0;   // landmarks further than 0.3 m from the truth
  std::vector<double> errors_m;
  double nees_sum = 0.0;  // normalised estimation error squared, mean 2 if consistent

  double detection_rate() const { return double(detected) / trials; }
  double within_rate() const { return double(within_tolerance) / trials; }
  double percentile_error_m(double q) const {
    auto sorted = errors_m;
    std::sort(sorted.begin(), sorted.end());
    return sorted.empty() ? 0.0
                          : sorted[std::min(sorted.size() - 1, std::size_t(q * sorted.size()))];
  }
};

std::ostream& operator<<(std::ostream& out, const Score& s) {
  return out << "detected " << s.detected << "/" << s.trials << ", within tolerance "
             << s.within_rate() * 100.0 << " %, median error " << s.percentile_error_m(0.5) * 100
             << " cm, 95th percentile " << s.percentile_error_m(0.95) * 100 << " cm, false "
             << s.false_positives << ", mean NEES " << s.nees_sum / std::max(1, s.detected);
}

void score(const std::vector<Landmark>& landmarks, const Eigen::Vector2d& truth, LandmarkKind kind,
           double tolerance_m, Score& s) {
  ++s.trials;
  const Landmark* best = nullptr;
  for (const auto& landmark : landmarks) {
    const double error = (landmark.position_m - truth).norm();
    if (landmark.kind != kind || error > 0.3) {
      ++s.false_positives;
      continue;
    }
    if (best == nullptr || error < (best->position_m - truth).norm()) best = &landmark;
  }
  if (best == nullptr) return;
  ++s.detected;
  const Eigen::Vector2d error = best->position_m - truth;
  s.errors_m.push_back(error.norm());
  s.within_tolerance += error.norm() <= tolerance_m ? 1 : 0;
  s.nees_sum += error.dot(best->covariance.inverse() * error);
}

Score corner_score(const LandmarkExtractorOptions& options, double range_m, bool convex,
                   double min_interior_deg, double max_interior_deg, std::uint64_t seed) {
  const LandmarkExtractor extractor(options);
  Rng rng = make_rng(seed, 0);
  Score s;
  for (int i = 0; i < 200; ++i) {
    const double interior =
        min_interior_deg + (max_interior_deg - min_interior_deg) * uniform01(rng);
    const Trial trial = corner_trial(rng, range_m, convex, interior);
    const LaserScan scan = trial.world.scan(Pose2(), LaserSpec::lms100(), rng);
    score(extractor.extract(scan).landmarks, trial.truth, LandmarkKind::kCorner, 0.05, s);
  }
  return s;
}

TEST(LandmarkExtractor, RightAngleCornersAt5mWithin5cm) {
  // The target: 95 % of corners within 5 cm at 5 m with LMS100 noise.
  for (const bool convex : {true, false}) {
    const Score s = corner_score({}, 5.0, convex, 90.0, 90.0, convex ? 1 : 2);
    std::cout << (convex ? "convex" : "concave") << " 90° corners at 5 m: " << s << "\n";
    EXPECT_GE(s.within_rate(), 0.95);
    EXPECT_GE(s.detection_rate(), 0.97);
    EXPECT_LE(s.false_positives, 4);
    // The covariance describes the error: mean NEES of a consistent 2D estimate is 2.
    EXPECT_GT(s.nees_sum / s.detected, 0.5);
    EXPECT_LT(s.nees_sum / s.detected, 5.0);
  }
}

TEST(LandmarkExtractor, CornersOfOtherAnglesAndRanges) {
  for (const double range : {2.0, 5.0, 8.0}) {
    const Score s = corner_score({}, range, true, 60.0, 130.0, 10 + std::uint64_t(range));
    std::cout << "convex 60-130° corners at " << range << " m: " << s << "\n";
    EXPECT_GE(s.within_rate(), range <= 5.0 ? 0.95 : 0.85) << range;
  }
}

TEST(LandmarkExtractor, FineScalePointAloneIsCoarserThanSideIntersection) {
  LandmarkExtractorOptions options;
  options.corner.intersect_sides = false;
  const Score point = corner_score(options, 5.0, true, 90.0, 90.0, 1);
  const Score refined = corner_score({}, 5.0, true, 90.0, 90.0, 1);
  std::cout << "fine-scale CSS point only: " << point << "\n";
  EXPECT_GE(point.detection_rate(), 0.95);
  // One beam at 5 m is 4.4 cm apart: the CSS point is within about a beam of the corner.
  EXPECT_LT(point.percentile_error_m(0.95), 0.10);
  EXPECT_LT(refined.percentile_error_m(0.5), point.percentile_error_m(0.5));
}

TEST(LandmarkExtractor, PolesAndTreesUpTo10m) {
  // Poles of 5-25 cm radius at 1.5-10 m. A pole narrower than three beams (0.5° each) cannot be
  // told from clutter and is not expected; those covering 3-5 beams are the hard cases.
  const LandmarkExtractor extractor;
  Rng rng = make_rng(3, 0);
  Score few;   // 3-5 beams on the pole
  Score many;  // more than 5
  int unresolvable_found = 0;
  for (int i = 0; i < 400; ++i) {
    const double range = 1.5 + 8.5 * uniform01(rng);
    const double radius = 0.05 + 0.2 * uniform01(rng);
    const double bearing = deg_to_rad(-120.0 + 240.0 * uniform01(rng));
    SyntheticScene world;
    const Eigen::Vector2d centre = range * unit(bearing);
    world.add_circle(centre, radius);
    world.add_segment({-20, 15}, {20, 15});  // a distant wall behind some of them
    const auto landmarks =
        extractor.extract(world.scan(Pose2(), LaserSpec::lms100(), rng)).landmarks;
    std::vector<Landmark> poles;  // the wall is straight; its ends are not corners
    for (const auto& l : landmarks) {
      if (l.kind == LandmarkKind::kPole) poles.push_back(l);
    }
    const double beams = 2.0 * std::asin(radius / range) / deg_to_rad(0.5);
    if (beams < 3.0) {
      unresolvable_found += poles.empty() ? 0 : 1;
      continue;
    }
    score(poles, centre, LandmarkKind::kPole, 0.05, beams <= 5.0 ? few : many);
  }
  std::cout << "poles on 3-5 beams: " << few << "\npoles on >5 beams: " << many << "\n";
  EXPECT_GE(many.detection_rate(), 0.98);
  EXPECT_GE(many.within_rate(), 0.95);
  EXPECT_GE(few.detection_rate(), 0.95);
  EXPECT_GE(few.within_rate(), 0.9);
  EXPECT_LE(few.false_positives + many.false_positives, 3);
  std::cout << "poles narrower than 3 beams found: " << unresolvable_found << "\n";
}

TEST(LandmarkExtractor, StraightWallsAndRoundColumnsGiveNoLandmarks) {
  const LandmarkExtractor extractor;
  Rng rng = make_rng(5, 0);
  int landmarks = 0;
  for (int i = 0; i < 50; ++i) {
    SyntheticScene world;
    world.add_segment({3, -10}, {3 + 4 * uniform01(rng), 10});  // a long wall, slanted
    // A round column of 1.2 m radius: curved but no corner, too large for a pole.
    world.add_circle({-2, 4 + uniform01(rng)}, 1.2);
    landmarks += static_cast<int>(
        extractor.extract(world.scan(Pose2(), LaserSpec::lms100(), rng)).landmarks.size());
  }
  EXPECT_LE(landmarks, 2);
}

TEST(LandmarkExtractor, RoomCornersAndPillarsTogether) {
  // A 10 x 8 m room with two pillars seen from inside: four concave corners, two poles.
  SyntheticScene world;
  world.add_box({-3, -3}, {7, 5});
  world.add_circle({2, 2}, 0.15);
  world.add_circle({4, -1.5}, 0.1);
  Rng rng = make_rng(9, 0);
  const LaserScan scan = world.scan(Pose2(0, 0, deg_to_rad(30)), LaserSpec::lms100(), rng);
  const auto result = LandmarkExtractor().extract(scan);
  const std::vector<Eigen::Vector2d> corners = {{-3, -3}, {7, -3}, {7, 5}, {-3, 5}};
  const Pose2 laser(0, 0, deg_to_rad(30));
  int corners_found = 0;
  int poles_found = 0;
  for (const auto& landmark : result.landmarks) {
    const Eigen::Vector2d in_map = laser * landmark.position_m;
    if (landmark.kind == LandmarkKind::kCorner) {
      for (const auto& c : corners) corners_found += (in_map - c).norm() < 0.05 ? 1 : 0;
    } else {
      poles_found += ((in_map - Eigen::Vector2d(2, 2)).norm() < 0.05 ||
                      (in_map - Eigen::Vector2d(4, -1.5)).norm() < 0.05)
                         ? 1
                         : 0;
    }
  }
  // The laser looks at 30°: the corner behind it at (-3, -3) is outside the 270° view... the
  // other three and both pillars are seen.
  EXPECT_GE(corners_found, 3);
  EXPECT_EQ(poles_found, 2);
  EXPECT_EQ(result.counts.poles, 2U);
  EXPECT_LE(result.landmarks.size(), 6U);
}

TEST(LandmarkExtractorOptions, NestedErrorsNameTheirKey) {
  LandmarkExtractorOptions options;
  options.pole.max_radius_m = 0.01;
  try {
    LandmarkExtractor extractor(options);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key(), "pole.max_radius_m");
  }
}

}  // namespace
}  // namespace laserslam

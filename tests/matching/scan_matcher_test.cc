#include "laserslam/matching/scan_matcher.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/scan_points.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::ScanGeometry;
using testing::SyntheticWorld;

struct MappedWorld {
  OccupancyGrid grid;
  DistanceField field{0.05, {}};
};

// The map a robot builds from exact poses: scans from `poses` inserted with their true pose.
MappedWorld map_of(const SyntheticWorld& world, const std::vector<Pose2>& poses,
                   const ScanGeometry& geometry) {
  MappedWorld mapped;
  const ScanInserter inserter;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const LaserScan scan = world.scan(poses[i], geometry, 0.01, 100 + i, 0.0);
    const auto changes =
        inserter.insert_tracking(make_range_data(scan, poses[i], {}), mapped.grid,
                                 mapped.field.occupied_value(), mapped.field.free_value());
    mapped.field.update(changes);
  }
  return mapped;
}

TEST(ScanMatcher, RecoversAKnownOffsetToSubCellAccuracy) {
  const SyntheticWorld world = SyntheticWorld::office_loop();
  ScanGeometry geometry;
  geometry.beams = 361;
  geometry.angle_increment_rad = deg_to_rad(0.5);
  const MappedWorld mapped =
      map_of(world, {{4.0, 1.0, 0.0}, {5.0, 1.1, 0.1}, {6.0, 0.9, -0.1}}, geometry);
  const Pose2 truth(5.3, 1.05, 0.05);
  const LaserScan scan = world.scan(truth, geometry, 0.01, 7, 0.0);
  const auto points = scan_points(scan, {});
  const ScanMatcher matcher;
  for (const Pose2& offset :
       {Pose2(0.15, -0.1, deg_to_rad(3.0)), Pose2(-0.12, 0.08, deg_to_rad(-4.0)),
        Pose2(0.04, 0.03, deg_to_rad(1.0))}) {
    const ScanMatch match = matcher.match(mapped.field, points, truth * offset);
    ASSERT_TRUE(match.valid);
    const double error = (match.pose.translation() - truth.translation()).norm();
    EXPECT_LT(error, 0.5 * mapped.grid.resolution_m()) << "start offset " << offset;
    EXPECT_LT(std::abs(normalize_angle(match.pose.theta() - truth.theta())), deg_to_rad(0.3));
    EXPECT_GT(match.score, 0.7);
    EXPECT_EQ(match.degenerate_directions, 0);
  }
}

TEST(ScanMatcher, CorrelativeSearchFindsLargeOffsets) {
  const SyntheticWorld world = SyntheticWorld::office_loop();
  const ScanGeometry geometry;
  const MappedWorld mapped = map_of(world, {{16.0, 2.0, 1.0}, {17.0, 3.0, 1.57}}, geometry);
  const Pose2 truth(17.0, 2.5, 1.4);
  const auto points = scan_points(world.scan(truth, geometry, 0.01, 9, 0.0), {});
  ScanMatcherOptions options;
  const Pose2 start = truth * Pose2(0.35, -0.3, deg_to_rad(40.0));
  const ScanMatch local = ScanMatcher(options).match(mapped.field, points, start);
  EXPECT_GT((local.pose.translation() - truth.translation()).norm(), 0.05)
      << "without the search the start is outside the basin (else this test proves nothing)";
  options.search_linear_window_m = 0.45;
  options.search_angular_window_rad = deg_to_rad(45.0);
  const ScanMatch searched = ScanMatcher(options).match(mapped.field, points, start);
  EXPECT_LT((searched.pose.translation() - truth.translation()).norm(), 0.025);
  EXPECT_LT(std::abs(normalize_angle(searched.pose.theta() - truth.theta())), deg_to_rad(0.5));
}

TEST(ScanMatcher, FeaturelessCorridorIsReportedNotSlidAlong) {
  const SyntheticWorld world = SyntheticWorld::corridor(60.0, 2.05);
  ScanGeometry geometry;
  geometry.range_max_m = 8.0;  // the corridor's ends are out of reach
  // A robot that drove down the corridor: walls mapped densely, and nothing else in reach.
  std::vector<Pose2> drive;
  for (int i = 0; i <= 80; ++i)
    drive.emplace_back(-9.5 + 0.25 * i, 0.1 * std::sin(i), 0.05 * std::cos(i));
  const MappedWorld mapped = map_of(world, drive, geometry);
  const Pose2 truth(0.5, 0.1, 0.02);
  const auto points = scan_points(world.scan(truth, geometry, 0.01, 11, 0.0), {});
  const ScanMatcher matcher;
  const Pose2 start = truth * Pose2(0.3, 0.12, deg_to_rad(2.0));
  const ScanMatch match = matcher.match(mapped.field, points, start);
  ASSERT_TRUE(match.valid);
  EXPECT_EQ(match.degenerate_directions, 1);
  // Across the corridor and in heading the scan pins the pose down ...
  EXPECT_NEAR(match.pose.y(), truth.y(), 0.01);
  EXPECT_NEAR(normalize_angle(match.pose.theta() - truth.theta()), 0.0, deg_to_rad(0.3));
  // ... along it the pose stays where the guess put it, and says so in its variance.
  EXPECT_NEAR(match.pose.x(), start.x(), 0.01);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> translation(
      match.covariance.topLeftCorner<2, 2>());
  const Eigen::Vector2d weakest = translation.eigenvectors().col(1);
  EXPECT_GT(std::abs(weakest.x()), 0.99) << "the weak direction is the corridor axis";
  EXPECT_GT(match.covariance(0, 0), 100.0 * match.covariance(1, 1)) << "sigma along ≥ 10× across";
}

TEST(ScanMatcher, TooFewPointsIsNoMatch) {
  const MappedWorld mapped;
  const ScanMatch match =
      ScanMatcher().match(mapped.field, {{1.0, 0.0}, {0.0, 1.0}}, Pose2(1.0, 2.0, 0.5));
  EXPECT_FALSE(match.valid);
  EXPECT_TRUE(match.pose.is_approx(Pose2(1.0, 2.0, 0.5)));
}

TEST(ScanMatcher, RejectsNonsenseOptions) {
  ScanMatcherOptions options;
  options.sigma_m = -0.1;
  EXPECT_THROW(ScanMatcher{options}, ConfigError);
  options = {};
  options.coarse_sigma_factor = 0.5;
  EXPECT_THROW(ScanMatcher{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam

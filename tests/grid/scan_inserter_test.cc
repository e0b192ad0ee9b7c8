#include "laserslam/grid/scan_inserter.h"

#include <gtest/gtest.h>

#include <numbers>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

RangeData one_ray(Eigen::Vector2d end, bool hit) {
  RangeData data;
  data.origin = {0.025, 0.025};
  (hit ? data.hits : data.misses).push_back(end);
  return data;
}

TEST(ScanInserter, HitMarksEndCellAndFreesTheRay) {
  OccupancyGrid grid;
  const ScanInserter inserter;
  const std::size_t updated = inserter.insert(one_ray({1.025, 0.025}, true), grid);
  EXPECT_EQ(updated, 21U);  // 20 free cells, one hit
  EXPECT_NEAR(grid.probability({20, 0}), 0.7, 1e-3);
  for (int x = 0; x < 20; ++x) EXPECT_NEAR(grid.probability({x, 0}), 0.4, 1e-3) << x;
  EXPECT_FALSE(grid.is_known({21, 0}));
}

TEST(ScanInserter, ClampsAtConfiguredBounds) {
  OccupancyGrid grid;
  InverseSensorModelOptions options;
  options.max_probability = 0.9;
  options.min_probability = 0.2;
  const ScanInserter inserter(options);
  for (int i = 0; i < 50; ++i) inserter.insert(one_ray({1.025, 0.025}, true), grid);
  EXPECT_NEAR(grid.probability({20, 0}), 0.9, 1e-3);
  EXPECT_NEAR(grid.probability({5, 0}), 0.2, 1e-3);
  // A clamped cell changes its mind after a few contrary observations.
  for (int i = 0; i < 6; ++i) inserter.insert(one_ray({2.025, 0.025}, true), grid);
  EXPECT_LT(grid.probability({20, 0}), 0.5);
}

TEST(ScanInserter, NoReturnRayClearsWithoutHit) {
  OccupancyGrid grid;
  const ScanInserter inserter;
  inserter.insert(one_ray({0.525, 0.025}, false), grid);
  for (int x = 0; x <= 10; ++x) EXPECT_LT(grid.probability({x, 0}), 0.5) << x;
  EXPECT_FALSE(grid.is_known({11, 0}));
}

TEST(ScanInserter, EachCellUpdatedOncePerScanAndHitsWin) {
  OccupancyGrid grid;
  const ScanInserter inserter;
  RangeData data;
  data.origin = {0.025, 0.025};
  data.hits = {{0.525, 0.025}, {1.025, 0.025}};  // the second ray crosses the first hit cell
  data.misses = {{1.525, 0.025}};
  inserter.insert(data, grid);
  EXPECT_NEAR(grid.probability({10, 0}), 0.7, 1e-3) << "hit not erased by the later rays";
  EXPECT_NEAR(grid.probability({3, 0}), 0.4, 1e-3) << "one miss, although three rays cross";
}

TEST(ScanInserter, TrackingListsCellsThatCrossTheOccupancyThreshold) {
  OccupancyGrid grid;
  const ScanInserter inserter;  // hit 0.7, miss 0.4
  const CellValue occupied = cell_value_from_log_odds(log_odds_from_probability(0.6));
  const InsertionChanges first =
      inserter.insert_tracking(one_ray({1.025, 0.025}, true), grid, occupied);
  EXPECT_EQ(first.cells_updated, 21U);
  ASSERT_EQ(first.became_occupied.size(), 1U);
  EXPECT_EQ(first.became_occupied.front(), (Cell{20, 0}));
  EXPECT_TRUE(first.became_free.empty()) << "unknown cells that get a miss were never occupied";
  // The same cell seen through twice: 0.7 -> 0.61 (still occupied) -> 0.51 (free).
  const InsertionChanges second =
      inserter.insert_tracking(one_ray({2.025, 0.025}, true), grid, occupied);
  EXPECT_TRUE(second.became_free.empty());
  const InsertionChanges third =
      inserter.insert_tracking(one_ray({2.025, 0.025}, true), grid, occupied);
  ASSERT_EQ(third.became_free.size(), 1U);
  EXPECT_EQ(third.became_free.front(), (Cell{20, 0}));
  EXPECT_TRUE(third.became_occupied.empty()) << "cell 40 was already occupied";
}

TEST(ScanInserter, RejectsNonsenseModel) {
  InverseSensorModelOptions options;
  options.hit_probability = 0.3;
  EXPECT_THROW(ScanInserter{options}, ConfigError);
  options = {};
  options.miss_probability = 0.6;
  EXPECT_THROW(ScanInserter{options}, ConfigError);
}

TEST(RangeData, SplitsHitsMissesAndNoReturns) {
  LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = std::numbers::pi / 2;
  scan.range_max_m = 20.0;
  scan.ranges_m = {2.0F, 25.0F, 15.0F};  // hit, no-return (beyond max), hit beyond usable range
  RangeDataOptions options;
  options.max_usable_range_m = 10.0;
  options.no_return_clear_distance_m = 3.0;
  const RangeData data = make_range_data(scan, Pose2(1, 0, 0), options);
  ASSERT_EQ(data.hits.size(), 1U);
  EXPECT_TRUE(data.hits[0].isApprox(Eigen::Vector2d(3, 0)));
  ASSERT_EQ(data.misses.size(), 2U);
  EXPECT_TRUE(data.misses[0].isApprox(Eigen::Vector2d(1, 3)));
  EXPECT_TRUE(data.misses[1].isApprox(Eigen::Vector2d(-9, 0), 1e-9));
}

}  // namespace
}  // namespace laserslam

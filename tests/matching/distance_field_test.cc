#include "laserslam/matching/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "laserslam/common/error.h"
#include "laserslam/common/random.h"
#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"

namespace laserslam {
namespace {

// Distance from `cell` to the nearest obstacle of `grid`, by brute force, clamped.
double brute_force_distance(const OccupancyGrid& grid, const DistanceField& field,
                            const Cell& cell) {
  double best = field.max_distance_m();
  const int reach = static_cast<int>(std::ceil(field.max_distance_m() / grid.resolution_m())) + 1;
  for (int y = cell.y - reach; y <= cell.y + reach; ++y) {
    for (int x = cell.x - reach; x <= cell.x + reach; ++x) {
      if (field.is_obstacle(grid.value({x, y}))) {
        best = std::min(best, std::hypot(x - cell.x, y - cell.y) * grid.resolution_m());
      }
    }
  }
  return best;
}

RangeData random_scan(Rng& rng, const Eigen::Vector2d& origin) {
  RangeData data;
  data.origin = origin;
  for (int i = 0; i < 60; ++i) {
    const double angle = 2.0 * 3.14159 * uniform01(rng);
    const double range = 0.3 + 1.2 * uniform01(rng);
    data.hits.push_back(origin + range * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return data;
}

TEST(DistanceField, FollowsTheGridThroughObstaclesAddedAndCleared) {
  OccupancyGrid grid;
  DistanceFieldOptions options;
  options.max_distance_m = 0.3;
  options.free_probability = options.occupied_probability;  // no hysteresis: the grid decides
  DistanceField field(grid.resolution_m(), options);
  const ScanInserter inserter;
  Rng rng = make_rng(3, 0);
  std::size_t freed = 0;
  for (int scan = 0; scan < 25; ++scan) {
    // Scans from moving origins cross earlier hits, so obstacles also turn free.
    const Eigen::Vector2d origin(0.2 * scan - 2.0, 0.1 * (scan % 5));
    const InsertionChanges changes = inserter.insert_tracking(
        random_scan(rng, origin), grid, field.occupied_value(), field.free_value());
    freed += changes.became_free.size();
    field.update(changes);
  }
  ASSERT_GT(freed, 10U) << "the test must exercise obstacles that disappear";
  const double step = field.max_distance_m() / DistanceField::kFar;
  for (int y = -40; y <= 40; ++y) {
    for (int x = -70; x <= 70; ++x) {
      ASSERT_NEAR(field.distance_m({x, y}), brute_force_distance(grid, field, {x, y}), 0.51 * step)
          << x << "," << y;
    }
  }
}

TEST(DistanceField, ObstaclesLeaveOnlyBelowTheFreeLevel) {
  OccupancyGrid grid;
  DistanceFieldOptions options;  // obstacle from p >= 0.6, free again below 0.45
  DistanceField field(grid.resolution_m(), options);
  const ScanInserter inserter;  // hit 0.7, miss 0.4
  RangeData hit;
  hit.origin = {0.025, 0.025};
  hit.hits = {{1.025, 0.025}};
  RangeData through;
  through.origin = {0.025, 0.025};
  through.hits = {{2.025, 0.025}};
  const auto apply = [&](const RangeData& data) {
    field.update(inserter.insert_tracking(data, grid, field.occupied_value(), field.free_value()));
  };
  apply(hit);
  EXPECT_TRUE(field.is_obstacle_cell({20, 0}));
  apply(through);  // p = 0.61
  apply(through);  // p = 0.51: below 0.6 but not below 0.45, still an obstacle
  EXPECT_TRUE(field.is_obstacle_cell({20, 0}));
  EXPECT_NEAR(field.distance_m({22, 0}), 0.1, 1e-9);
  apply(through);  // p = 0.41: gone, and the field forgets it
  EXPECT_FALSE(field.is_obstacle_cell({20, 0}));
  EXPECT_DOUBLE_EQ(field.distance_m({22, 0}), field.max_distance_m())
      << "the nearest obstacle left (cell 40) is out of reach";
}

TEST(DistanceField, BilinearSampleIsExactAtCentresAndHasTheSlopeOfTheField) {
  OccupancyGrid grid;
  DistanceField field(grid.resolution_m(), {});
  for (int y = -20; y <= 20; ++y) field.add_obstacle({0, y});  // a wall along x = 0.025
  // Cell (4, 0) is 0.2 m from the wall; its centre is at (0.225, 0.025).
  EXPECT_NEAR(field.sample({0.225, 0.025}).distance_m, 0.2, 0.002);
  // Halfway between the centres of cells 4 and 5: the mean, and the slope along x is 1.
  const auto mid = field.sample({0.25, 0.04});
  EXPECT_NEAR(mid.distance_m, 0.225, 0.002);
  EXPECT_NEAR(mid.gradient.x(), 1.0, 0.02);
  EXPECT_NEAR(mid.gradient.y(), 0.0, 0.02);
  // Far from everything: clamped, flat.
  const auto far = field.sample({5.0, 5.0});
  EXPECT_DOUBLE_EQ(far.distance_m, field.max_distance_m());
  EXPECT_EQ(far.gradient, Eigen::Vector2d::Zero());
}

TEST(DistanceField, CopiesShareTilesUntilOneOfThemWrites) {
  OccupancyGrid grid;
  DistanceField field(grid.resolution_m(), {});
  for (int x = 0; x < 200; ++x) field.add_obstacle({x, 0});
  const std::size_t tiles = field.allocated_tile_count();
  EXPECT_GT(tiles, 4U);
  DistanceField copy = field;
  EXPECT_EQ(field.unique_tile_bytes(), 0U) << "all tiles shared after the copy";
  copy.add_obstacle({5, 5});
  EXPECT_GT(copy.unique_tile_bytes(), 0U);
  // Distance codes and nearest-obstacle offsets of the (at most 4) tiles around the obstacle.
  EXPECT_LE(copy.unique_tile_bytes(), 4 * (sizeof(TiledLayer<DistanceField::Code>::Tile) +
                                           sizeof(TiledLayer<std::uint16_t>::Tile)))
      << "only the tiles around the new obstacle are copied";
  EXPECT_NE(copy.code({5, 6}), field.code({5, 6}));
  // Re-adding an obstacle that changes nothing copies nothing.
  DistanceField again = field;
  again.add_obstacle({10, 0});
  EXPECT_EQ(again.unique_tile_bytes(), 0U);
}

TEST(DistanceField, FromGridFindsEveryObstacle) {
  OccupancyGrid grid;
  grid.set_probability({10, 10}, 0.9);
  grid.set_probability({12, 10}, 0.55);  // below the obstacle threshold (0.6)
  const DistanceField field = DistanceField::from_grid(grid, {});
  EXPECT_DOUBLE_EQ(field.distance_m({10, 10}), 0.0);
  EXPECT_NEAR(field.distance_m({12, 10}), 0.1, 0.002);
}

TEST(DistanceField, RejectsNonsenseOptions) {
  DistanceFieldOptions options;
  options.max_distance_m = 0.0;
  EXPECT_THROW(DistanceField(0.05, options), ConfigError);
  options.max_distance_m = 0.5;
  options.occupied_probability = 0.3;
  EXPECT_THROW(DistanceField(0.05, options), ConfigError);
}

}  // namespace
}  // namespace laserslam

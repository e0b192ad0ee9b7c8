// The layered lawn map: evidence per layer, and a later pass replacing an earlier one.
#include "laserslam/perception/layered_grid.h"

#include <gtest/gtest.h>

namespace laserslam {
namespace {

constexpr double kLaserHeight = 0.5;

ProjectedPoint point(double x, double y, double height) {
  ProjectedPoint p;
  p.point_m = {x, y, height};
  p.height_m = height;
  p.height_class = classify_height(height, kLaserHeight, HeightClassOptions{});
  return p;
}

// A scan from (0, 0) whose beams end at the given points.
ProjectedGimbalScan scan_of(std::vector<ProjectedPoint> points, double t) {
  ProjectedGimbalScan scan;
  scan.timestamp_s = t;
  scan.origin_m = {0.0, 0.0, kLaserHeight};
  scan.laser_height_m = kLaserHeight;
  scan.crossing_height_m = kLaserHeight - HeightClassOptions{}.crossing_margin_m;
  scan.points = std::move(points);
  return scan;
}

// Low-object hits over [x0, x1] × [-0.2, 0.2] on a 2 cm lattice.
std::vector<ProjectedPoint> bed_top(double x0, double x1) {
  std::vector<ProjectedPoint> points;
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) {
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.02) points.push_back(point(x, y, 0.3));
  }
  return points;
}

std::vector<ProjectedPoint> ground(double x0, double x1) {
  std::vector<ProjectedPoint> points;
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) {
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.02) points.push_back(point(x, y, 0.0));
  }
  return points;
}

TEST(LayeredGrid, LayersFromHeightClassesAndRays) {
  LayeredGrid grid;
  std::vector<ProjectedPoint> points = bed_top(2.0, 2.5);
  for (const auto& g : ground(1.0, 1.5)) points.push_back(g);
  points.push_back(point(4.0, 0.0, 0.5));  // a post at laser height
  for (int k = 0; k < 2; ++k) grid.insert(scan_of(points, k), 0);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kLowObject);
  EXPECT_EQ(grid.layer(grid.cell_of({1.2, 0.1})), LawnLayer::kFree);      // ground seen
  EXPECT_EQ(grid.layer(grid.cell_of({0.6, 0.0})), LawnLayer::kFree);      // crossed by rays
  EXPECT_EQ(grid.layer(grid.cell_of({4.0, 0.0})), LawnLayer::kObstacle);  // hit by both scans
  EXPECT_EQ(grid.layer(grid.cell_of({4.5, 0.0})), LawnLayer::kUnknown);   // behind the post
  EXPECT_EQ(grid.layer(grid.cell_of({-1.0, 3.0})), LawnLayer::kUnknown);
}

TEST(LayeredGrid, ObstacleNeedsRepeatedHitsAndLosesToCrossings) {
  LayeredGrid grid;
  grid.insert(scan_of({point(3.0, 0.0, 0.5)}, 0.0), 0);
  EXPECT_EQ(grid.layer(grid.cell_of({3.0, 0.0})), LawnLayer::kFree);  // one hit: not yet
  grid.insert(scan_of({point(3.0, 0.0, 0.5)}, 1.0), 0);
  EXPECT_EQ(grid.layer(grid.cell_of({3.0, 0.0})), LawnLayer::kObstacle);
  for (int k = 0; k < 3; ++k) grid.insert(scan_of({point(5.0, 0.0, 0.5)}, 2.0 + k), 0);
  // Two hits against three crossings in the same pass: the obstacle is gone (it moved away).
  EXPECT_EQ(grid.layer(grid.cell_of({3.0, 0.0})), LawnLayer::kFree);
}

TEST(LayeredGrid, LaterPassReplacesAMovedBed) {
  LayeredGrid grid;
  // Pass 0: a bed at x in [2, 2.5], seen by three scans.
  for (int k = 0; k < 3; ++k) grid.insert(scan_of(bed_top(2.0, 2.5), k), 0);
  ASSERT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kLowObject);
  const std::size_t old_points = grid.points().size();
  // Pass 1, one scan: the ground where the bed was, the bed now at x in [3.5, 4].
  std::vector<ProjectedPoint> moved = ground(2.0, 2.5);
  for (const auto& p : bed_top(3.5, 4.0)) moved.push_back(p);
  grid.insert(scan_of(moved, 100.0), 1);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kFree);
  EXPECT_EQ(grid.layer(grid.cell_of({3.7, 0.0})), LawnLayer::kLowObject);
  // The old bed's points are no longer current; the new one's are.
  for (std::size_t i = 0; i < grid.points().size(); ++i) {
    EXPECT_EQ(grid.is_current(grid.points()[i]), i >= old_points) << i;
  }
  const LayeredCell* cell = grid.find(grid.cell_of({2.2, 0.0}));
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->surface_pass, 1);
  EXPECT_EQ(cell->low_hits, 0);
  EXPECT_FLOAT_EQ(cell->last_seen_s, 100.0F);
}

TEST(LayeredGrid, LaterPassRaysRunningBelowTheOldTopRefuteIt) {
  // Tilted rays from (0, 0, 0.5) down to the ground at x = `reach` along y in [-0.2, 0.2].
  const auto tilted_to = [](double reach, double t) {
    std::vector<ProjectedPoint> ends;
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.02) ends.push_back(point(reach, y, 0.0));
    ProjectedGimbalScan scan = scan_of(ends, t);
    scan.tilt_rad = 0.2;
    return scan;
  };
  LayeredGrid grid;
  grid.insert(scan_of(bed_top(2.0, 2.5), 0.0), 0);
  // Same pass: rays over the bed's cells (the bed's own face cells, a partly covered cell)
  // are no evidence against it.
  grid.insert(tilted_to(3.0, 1.0), 0);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kLowObject);
  // Later pass, rays reaching the ground at 8 m: over the bed they run at 0.34..0.37 m, above
  // its 0.3 m top, so the bed may still be there.
  grid.insert(tilted_to(8.0, 10.0), 1);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kLowObject);
  // Later pass, rays reaching the ground at 3 m: over the bed they run at 0.08..0.17 m, through
  // where the bed was: it is gone, though no beam ended there.
  grid.insert(tilted_to(3.0, 20.0), 1);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kFree);
  EXPECT_EQ(grid.find(grid.cell_of({2.2, 0.0}))->surface_pass, 1);
}

TEST(LayeredGrid, LevelRaysDoNotEraseLowObjectsTheyPassAbove) {
  LayeredGrid grid;
  grid.insert(scan_of(bed_top(2.0, 2.5), 0.0), 0);
  // Pass 1 sees only a wall at laser height beyond the bed: its rays cross the bed's cells.
  for (int k = 0; k < 3; ++k) {
    grid.insert(scan_of({point(6.0, 0.0, 0.5), point(6.0, 0.1, 0.5)}, 50.0 + k), 1);
  }
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kLowObject);
  EXPECT_EQ(grid.layer(grid.cell_of({6.0, 0.0})), LawnLayer::kObstacle);
}

TEST(LayeredGrid, OnlyLevelScansCountRaysAgainstTallObstacles) {
  LayeredGrid grid;
  // Two level scans hit a table's edge at (2, 0); six tilted ones pass under it to the ground
  // at 3 m: they say nothing about the table top.
  for (int k = 0; k < 2; ++k) grid.insert(scan_of({point(2.0, 0.0, 0.5)}, k), 0);
  for (int k = 0; k < 6; ++k) {
    ProjectedGimbalScan tilted = scan_of({point(3.0, 0.0, 0.0)}, 10.0 + k);
    tilted.tilt_rad = 0.1 * (k + 1);
    grid.insert(tilted, 0);
  }
  EXPECT_EQ(grid.layer(grid.cell_of({2.0, 0.0})), LawnLayer::kObstacle);
  EXPECT_EQ(grid.layer(grid.cell_of({3.0, 0.0})), LawnLayer::kFree);  // ground seen
  EXPECT_EQ(grid.find(grid.cell_of({1.5, 0.0}))->crossings, 2);       // the level rays only
}

TEST(LayeredGrid, LevelRaysCountOnlyWhileNearTheLasersHeight) {
  LayeredGrid grid;
  // A pitched platform: a "level" ray running down to the ground at 5 m stays within 1 cm of
  // the laser's height for its first 10 cm only.
  grid.insert(scan_of({point(5.0, 0.0, 0.0)}, 0.0), 0);
  EXPECT_EQ(grid.find(grid.cell_of({0.02, 0.0}))->crossings, 1);
  EXPECT_EQ(grid.find(grid.cell_of({2.0, 0.0})), nullptr);
}

TEST(LayeredGrid, OlderPassArrivingLateIsIgnored) {
  LayeredGrid grid;
  grid.insert(scan_of(ground(2.0, 2.5), 10.0), 1);
  grid.insert(scan_of(bed_top(2.0, 2.5), 0.0), 0);
  EXPECT_EQ(grid.layer(grid.cell_of({2.2, 0.0})), LawnLayer::kFree);
}

TEST(LayeredGrid, OneScanCountsOncePerCell) {
  LayeredGrid grid;
  // 400 low hits in one cell from a single scan are one observation, like 400 ground hits.
  std::vector<ProjectedPoint> points;
  for (int i = 0; i < 400; ++i) points.push_back(point(2.01 + 0.0001 * (i % 20), 0.01, 0.3));
  grid.insert(scan_of(points, 0.0), 0);
  points.clear();
  for (int i = 0; i < 2; ++i) points.push_back(point(2.02, 0.02, 0.0));
  grid.insert(scan_of(points, 1.0), 0);
  grid.insert(scan_of(points, 2.0), 0);
  const LayeredCell* cell = grid.find(grid.cell_of({2.02, 0.02}));
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->low_hits, 1);
  EXPECT_EQ(cell->ground_hits, 2);
  EXPECT_EQ(grid.layer(grid.cell_of({2.02, 0.02})), LawnLayer::kFree);
}

}  // namespace
}  // namespace laserslam

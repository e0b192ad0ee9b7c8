#include "laserslam/landmarks/contour.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

LaserScan scan_of(std::vector<float> ranges) {
  LaserScan scan;
  scan.angle_min_rad = -deg_to_rad(10.0);
  scan.angle_increment_rad = deg_to_rad(0.5);
  scan.range_min_m = 0.05;
  scan.range_max_m = 18.0;
  scan.ranges_m = std::move(ranges);
  return scan;
}

TEST(SplitContours, SplitsAtRangeJumpsAndNoReturns) {
  // 5 beams on a wall at 4 m, a jump to 2 m (an object in front), a no-return, 3 beams at 4 m.
  const auto contours =
      split_contours(scan_of({4, 4, 4, 4, 4, 2, 2, 2, 2, 18, 4, 4, 4}), ContourOptions{});
  ASSERT_EQ(contours.size(), 3U);
  EXPECT_EQ(contours[0].beams, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(contours[1].beams, (std::vector<std::size_t>{5, 6, 7, 8}));
  EXPECT_EQ(contours[2].beams, (std::vector<std::size_t>{10, 11, 12}));
  // The near object occludes on both sides; the wall is occluded by it at its end.
  EXPECT_TRUE(contours[1].front_at_start);
  EXPECT_TRUE(contours[1].front_at_end);
  EXPECT_FALSE(contours[0].front_at_end);
  EXPECT_TRUE(contours[0].front_at_start);  // scan border
  EXPECT_TRUE(contours[2].front_at_start);  // after a no-return
}

TEST(SplitContours, JumpThresholdGrowsWithRange) {
  // 0.5° spacing at 16 m is 14 cm, plus a 0.5 m step: relative threshold 0.06 · 16 = 0.96 m.
  ContourOptions options;
  const auto far = split_contours(scan_of({16.0F, 16.0F, 16.5F, 16.5F}), options);
  EXPECT_EQ(far.size(), 1U);
  const auto near = split_contours(scan_of({2.0F, 2.0F, 2.5F, 2.5F}), options);
  EXPECT_EQ(near.size(), 2U);
}

TEST(SplitContours, BeamsBeyondMaxRangeAreDropped) {
  ContourOptions options;
  options.max_range_m = 10.0;
  const auto contours = split_contours(scan_of({5, 5, 12, 12, 5, 5}), options);
  ASSERT_EQ(contours.size(), 2U);
  EXPECT_EQ(contours[0].size(), 2U);
}

TEST(SplitContours, EmptyScanHasNoContours) {
  EXPECT_TRUE(split_contours(scan_of({}), ContourOptions{}).empty());
  EXPECT_TRUE(split_contours(scan_of({0, 18, 0}), ContourOptions{}).empty());
}

TEST(ContourOptions, RejectsAbsurdValues) {
  ContourOptions options;
  options.jump_distance_m = -1.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.jump_ratio = 2.0;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam

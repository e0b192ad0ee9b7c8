#include "laserslam/eval/error_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace laserslam {
namespace {

TEST(ErrorStatistics, MeanSampleDeviationRmseMedianAndExtremes) {
  const ErrorStatistics s = compute_statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4U);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(5.0 / 3.0));  // Σ(x - 2.5)² = 5, n - 1 = 3
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(compute_statistics({5.0, 1.0, 3.0}).median, 3.0);
}

TEST(ErrorStatistics, OneValueHasNoSpreadAndNoneHasNoFigures) {
  const ErrorStatistics one = compute_statistics({0.25});
  EXPECT_DOUBLE_EQ(one.mean, 0.25);
  EXPECT_EQ(one.standard_deviation, 0.0);
  const ErrorStatistics none = compute_statistics({});
  EXPECT_EQ(none.count, 0U);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.rmse));
}

TEST(ErrorStatistics, DeviationKeepsItsDigitsFarFromZero) {
  // The one-pass formula Σx²/n - mean² cancels catastrophically here.
  const ErrorStatistics s = compute_statistics({1e8 + 1.0, 1e8 + 2.0, 1e8 + 3.0});
  EXPECT_NEAR(s.standard_deviation, 1.0, 1e-9);
}

}  // namespace
}  // namespace laserslam

#include "laserslam/slam/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace laserslam {
namespace {

TEST(EffectiveSampleSize, IsNForUniformAndOneForADegenerateSet) {
  EXPECT_NEAR(effective_sample_size(std::vector<double>(10, 0.1)), 10.0, 1e-12);
  EXPECT_NEAR(effective_sample_size({1.0, 0.0, 0.0, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(effective_sample_size({0.5, 0.5, 0.0, 0.0}), 2.0, 1e-12);
}

TEST(LowVarianceResampling, CopiesEachParticleFloorOrCeilOfNTimesItsWeight) {
  const std::vector<double> weights = {0.42, 0.03, 0.25, 0.0, 0.17, 0.13};
  const double n = static_cast<double>(weights.size());
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng = make_rng(seed, 0);
    const std::vector<std::size_t> indices = low_variance_resample(weights, rng);
    ASSERT_EQ(indices.size(), weights.size());
    EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end())) << "in order";
    for (std::size_t i = 0; i < weights.size(); ++i) {
      const auto copies = static_cast<double>(std::count(indices.begin(), indices.end(), i));
      EXPECT_GE(copies, std::floor(n * weights[i]) - 1e-9) << "particle " << i << " seed " << seed;
      EXPECT_LE(copies, std::ceil(n * weights[i]) + 1e-9) << "particle " << i << " seed " << seed;
    }
  }
}

TEST(LowVarianceResampling, UniformWeightsKeepEveryParticleOnce) {
  Rng rng = make_rng(1, 0);
  const std::vector<std::size_t> indices =
      low_variance_resample(std::vector<double>(8, 0.125), rng);
  std::vector<std::size_t> expected(8);
  std::iota(expected.begin(), expected.end(), 0U);
  EXPECT_EQ(indices, expected);
}

TEST(LowVarianceResampling, SameSeedSameDraw) {
  const std::vector<double> weights = {0.1, 0.2, 0.3, 0.4};
  Rng a = make_rng(7, 3);
  Rng b = make_rng(7, 3);
  EXPECT_EQ(low_variance_resample(weights, a), low_variance_resample(weights, b));
}

}  // namespace
}  // namespace laserslam

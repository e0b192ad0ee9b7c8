#include "laserslam/navigation/distance_transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/random.h"

namespace laserslam {
namespace {

TEST(SquaredDistanceTransform, MatchesBruteForceOnRandomRasters) {
  Rng rng = make_rng(1, 0);
  for (int trial = 0; trial < 20; ++trial) {
    const int width = 5 + static_cast<int>(uniform01(rng) * 40);
    const int height = 5 + static_cast<int>(uniform01(rng) * 40);
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(width * height), 0);
    for (auto& b : blocked) b = uniform01(rng) < 0.05 ? 1 : 0;
    blocked[0] = 1;
    const auto distance = squared_distance_transform(blocked, width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        double best = 1e30;
        for (int v = 0; v < height; ++v) {
          for (int u = 0; u < width; ++u) {
            if (blocked[static_cast<std::size_t>(v * width + u)] != 0) {
              best = std::min(best, double((x - u) * (x - u) + (y - v) * (y - v)));
            }
          }
        }
        ASSERT_FLOAT_EQ(distance[static_cast<std::size_t>(y * width + x)], float(best))
            << x << "," << y << " in " << width << "x" << height;
      }
    }
  }
}

TEST(SquaredDistanceTransform, EmptyRasterIsFarEverywhere) {
  const auto distance = squared_distance_transform(std::vector<std::uint8_t>(12, 0), 4, 3);
  for (const float d : distance) EXPECT_GT(d, 1e18F);
}

}  // namespace
}  // namespace laserslam

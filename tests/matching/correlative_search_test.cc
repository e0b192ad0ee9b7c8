// The exhaustive correlative search over a lattice: the best-scoring pose wins, a penalty breaks
// ties towards the initial pose, and the poses are the initial one plus whole lattice steps.
#include "laserslam/matching/correlative_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace laserslam {
namespace {

const SearchLattice kLattice{0.05, 3, 0.01, 2};

// Scores peaking at the lattice offset (2, -1, 1).
void peaked(double theta, std::vector<double>& scores, const Pose2& initial) {
  const int a =
      static_cast<int>(std::lround((theta - initial.theta()) / kLattice.angular_step_rad));
  std::size_t k = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx)
      scores[k++] = 10.0 - (dx - 2) * (dx - 2) - (dy + 1) * (dy + 1) - (a - 1) * (a - 1);
}

TEST(CorrelativeSearch, FindsTheBestPoseOfTheLattice) {
  const Pose2 initial(1.0, 2.0, 0.3);
  const Pose2 best = exhaustive_search(
      initial, kLattice,
      [&](double theta, std::vector<double>& scores) { peaked(theta, scores, initial); },
      [](const LatticeOffset&) { return 0.0; });
  EXPECT_NEAR(best.x(), 1.10, 1e-12);
  EXPECT_NEAR(best.y(), 1.95, 1e-12);
  EXPECT_NEAR(best.theta(), 0.31, 1e-12);
}

TEST(CorrelativeSearch, APenaltyKeepsEqualScoresAtTheInitialPose) {
  const Pose2 initial(1.0, 2.0, 0.3);
  const auto flat = [](double, std::vector<double>& scores) {
    std::fill(scores.begin(), scores.end(), 1.0);
  };
  const Pose2 best = exhaustive_search(initial, kLattice, flat, [](const LatticeOffset& o) {
    return 1e-6 * (std::abs(o.dx) + std::abs(o.dy) + std::abs(o.da));
  });
  EXPECT_EQ(best.x(), initial.x());
  EXPECT_EQ(best.y(), initial.y());
  EXPECT_EQ(best.theta(), initial.theta());
}

}  // namespace
}  // namespace laserslam

#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// The poses an exhaustive correlative search scores about an initial pose: ± linear_steps steps
// of linear_step_m in x and in y, ± angular_steps steps of angular_step_rad in heading.
struct SearchLattice {
  double linear_step_m = 0.05;
  int linear_steps = 0;
  double angular_step_rad = 0.01;
  int angular_steps = 0;

  int side() const { return 2 * linear_steps + 1; }
};

// A lattice pose as its steps from the initial pose.
struct LatticeOffset {
  int dx = 0;
  int dy = 0;
  int da = 0;
};

// Exhaustive correlative search (Olson 2009, "Real-time correlative scan matching", Sec. III):
// every pose of the lattice is scored and the best, after a penalty on its offset (a prior, or a
// preference for the smaller correction among equals), wins; the first in the order heading, dy,
// dx among equals. What is scored against is the caller's: score_heading(theta_rad, scores) fills
// the scores of every translation at one heading, row by row (dy, then dx; side() × side()), so
// that a map with a fast row access (DistanceField::for_each_code_in) reads it a row at a time.
// penalty(LatticeOffset) is subtracted from a score before comparison. The branch-and-bound
// search (branch_and_bound_search.h) finds the same optimum of a lattice over windows too large
// for this one.
template <typename ScoreHeading, typename Penalty>
Pose2 exhaustive_search(const Pose2& initial, const SearchLattice& lattice,
                        ScoreHeading&& score_heading, Penalty&& penalty) {
  const int steps = lattice.linear_steps;
  const auto side = static_cast<std::size_t>(lattice.side());
  std::vector<double> scores(side * side);
  double best_score = -std::numeric_limits<double>::infinity();
  Pose2 best = initial;
  for (int a = -lattice.angular_steps; a <= lattice.angular_steps; ++a) {
    const double theta = initial.theta() + a * lattice.angular_step_rad;
    std::fill(scores.begin(), scores.end(), 0.0);
    score_heading(theta, scores);
    const double* score_at = scores.data();
    for (int dy = -steps; dy <= steps; ++dy) {
      for (int dx = -steps; dx <= steps; ++dx) {
        const double score = *score_at++ - penalty(LatticeOffset{dx, dy, a});
        if (score > best_score) {
          best_score = score;
          best = Pose2(initial.x() + dx * lattice.linear_step_m,
                       initial.y() + dy * lattice.linear_step_m, theta);
        }
      }
    }
  }
  return best;
}

}  // namespace laserslam

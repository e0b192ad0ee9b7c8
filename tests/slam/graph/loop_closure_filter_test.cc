#include <gtest/gtest.h>

#include "laserslam/slam/graph/loop_closure.h"

namespace laserslam {
namespace {

// A straight path of 100 nodes 1 m apart along x as the graph estimates it, and one submap at
// the origin. A loop closure that finds node i at (i, dy) in the submap says the graph has the
// node dy off across the path.
struct StraightPath {
  StraightPath() {
    for (int i = 0; i < 100; ++i) {
      nodes.emplace_back(static_cast<double>(i), 0.0, 0.0);
      path_m.push_back(static_cast<double>(i));
    }
    submaps.emplace_back();
  }
  LoopClosureFilter::Estimate estimate() const { return {&nodes, &submaps, &path_m}; }
  std::vector<Pose2> nodes;
  std::vector<Pose2> submaps;
  std::vector<double> path_m;
};

LoopClosureMatch match_of(std::size_t node, double dy, double dtheta = 0.0) {
  LoopClosureMatch match;
  match.node = node;
  match.submap = 0;
  match.relative = Pose2(static_cast<double>(node), dy, dtheta);
  return match;
}

std::vector<std::size_t> nodes_of(const std::vector<LoopClosureMatch>& matches) {
  std::vector<std::size_t> nodes;
  for (const auto& match : matches) nodes.push_back(match.node);
  return nodes;
}

TEST(LoopClosureFilter, TakesAMatchThatAgreesWithTheGraphAtOnce) {
  const StraightPath path;
  LoopClosureFilter filter(LoopClosureOptions{});  // agrees: within 0.1 m and 0.05 rad
  EXPECT_EQ(nodes_of(filter.filter({match_of(50, 0.05, 0.02)}, path.estimate())),
            (std::vector<std::size_t>{50}));
  EXPECT_EQ(filter.waiting(), 0U);
}

TEST(LoopClosureFilter, ALargeCorrectionWaitsUntilTwoOtherMatchesImplyTheSame) {
  const StraightPath path;
  LoopClosureFilter filter(LoopClosureOptions{});  // corroborating_matches = 2
  EXPECT_TRUE(filter.filter({match_of(50, 0.5)}, path.estimate()).empty());
  EXPECT_TRUE(filter.filter({match_of(52, 0.52)}, path.estimate()).empty());
  EXPECT_EQ(filter.waiting(), 2U);
  // The third, 0.5 m off like the others, corroborates both: all three are taken together.
  EXPECT_EQ(nodes_of(filter.filter({match_of(54, 0.49)}, path.estimate())),
            (std::vector<std::size_t>{50, 52, 54}));
  EXPECT_EQ(filter.waiting(), 0U);
}

TEST(LoopClosureFilter, MatchesThatContradictEachOtherAreNeverTaken) {
  // A row of identical doors: each match moves its node by a different amount (0.5, −0.5 and
  // 1.5 m, or a turn), so no two imply the same correction.
  const StraightPath path;
  LoopClosureFilter filter(LoopClosureOptions{});
  EXPECT_TRUE(filter
                  .filter({match_of(50, 0.5), match_of(51, -0.5), match_of(52, 1.5),
                           match_of(53, 0.5, 0.3)},
                          path.estimate())
                  .empty());
  EXPECT_EQ(filter.waiting(), 4U);
  // A match waits at most pending_nodes (40) nodes: when node 95 is matched, all four expire.
  EXPECT_TRUE(filter.filter({match_of(95, 0.9)}, path.estimate()).empty());
  EXPECT_EQ(filter.waiting(), 1U) << "only the newest is still waiting";
}

}  // namespace
}  // namespace laserslam

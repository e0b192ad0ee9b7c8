// The branch-and-bound search's spec (Hess et al. 2016, Sec. V.C): it finds the pose of a scan in
// a map over a window of metres and the whole circle, and what it finds is the best pose of the
// search lattice, exactly as an exhaustive search would.
#include "laserslam/matching/branch_and_bound_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/geometry/angle.h"
#include "laserslam/matching/matchable_map.h"
#include "laserslam/matching/scan_points.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::ScanGeometry;
using testing::SyntheticWorld;

// The office loop mapped from three poses along its south corridor.
MatchableMap office_map() {
  const SyntheticWorld world = SyntheticWorld::office_loop();
  MatchableMap map(GridOptions{}, DistanceFieldOptions{});
  const ScanInserter inserter;
  ScanGeometry geometry;
  geometry.angle_min_rad = -3.1;
  geometry.angle_increment_rad = 0.01;
  geometry.beams = 621;
  for (const Pose2& pose : {Pose2(2.0, 1.0, 0.0), Pose2(5.0, 1.0, 0.0), Pose2(8.0, 1.0, 0.0)}) {
    map.insert(world.scan(pose, geometry, 0.0, 1, 0.0), pose, RangeDataOptions{}, inserter);
  }
  return map;
}

std::vector<Eigen::Vector2d> scan_at(const Pose2& pose) {
  ScanGeometry geometry;
  geometry.angle_min_rad = -3.1;
  geometry.angle_increment_rad = 0.01;
  geometry.beams = 621;
  return scan_points(SyntheticWorld::office_loop().scan(pose, geometry, 0.005, 2, 0.0), {});
}

BranchAndBoundOptions with_min_score(double min_score) {
  BranchAndBoundOptions options;
  options.min_score = min_score;
  return options;
}

PrecomputationStack stack_of(const MatchableMap& map, int depth) {
  const auto bounds = map.grid.known_bounds();
  return {map.grid, map.field, bounds->first, bounds->second, {depth, 0.075, 0.3}};
}

TEST(BranchAndBoundSearch, FindsAScanMetresAndRadiansAwayFromItsGuess) {
  const MatchableMap map = office_map();
  const PrecomputationStack stack = stack_of(map, 7);
  const Pose2 truth(4.3, 1.2, 0.2);
  const Pose2 guess = truth * Pose2(1.3, -0.9, -0.6);
  const auto found =
      branch_and_bound_search(stack, scan_at(truth), guess, {2.5, 0.8}, with_min_score(0.5));
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((found->pose.translation() - truth.translation()).norm(), 0.06) << found->pose;
  EXPECT_LT(std::abs(normalize_angle(found->pose.theta() - truth.theta())), 0.02);
  EXPECT_GT(found->score, 0.7);
}

TEST(BranchAndBoundSearch, SearchesTheWholeCircle) {
  const MatchableMap map = office_map();
  const PrecomputationStack stack = stack_of(map, 7);
  const Pose2 truth(6.1, 0.9, -2.5);
  const Pose2 guess(6.5, 1.3, 1.0);  // 3.5 rad off
  const auto found =
      branch_and_bound_search(stack, scan_at(truth), guess, {1.0, 3.2}, with_min_score(0.5));
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((found->pose.translation() - truth.translation()).norm(), 0.06) << found->pose;
  EXPECT_LT(std::abs(normalize_angle(found->pose.theta() - truth.theta())), 0.02);
}

TEST(BranchAndBoundSearch, ReturnsTheBestPoseOfTheLatticeLikeAnExhaustiveSearch) {
  const MatchableMap map = office_map();
  const PrecomputationStack deep = stack_of(map, 6);
  const PrecomputationStack flat = stack_of(map, 1);  // level 0 only: every leaf is scored
  const Pose2 truth(3.2, 1.1, 0.05);
  const Pose2 guess = truth * Pose2(0.4, 0.3, 0.1);
  const auto points = scan_at(truth);
  const auto pruned =
      branch_and_bound_search(deep, points, guess, {0.6, 0.15}, with_min_score(0.0));
  const auto exhaustive =
      branch_and_bound_search(flat, points, guess, {0.6, 0.15}, with_min_score(0.0));
  ASSERT_TRUE(pruned && exhaustive);
  EXPECT_DOUBLE_EQ(pruned->score, exhaustive->score);
  EXPECT_TRUE(pruned->pose.is_approx(exhaustive->pose, 1e-9)) << pruned->pose << exhaustive->pose;
}

// A rival search (the best pose away from a match already found) drops whole subtrees inside the
// excluded region: it must still return what scoring every leaf would.
TEST(BranchAndBoundSearch, ExcludingTheMatchGivesTheBestPoseOutsideItLikeAnExhaustiveSearch) {
  const MatchableMap map = office_map();
  const PrecomputationStack deep = stack_of(map, 6);
  const PrecomputationStack flat = stack_of(map, 1);
  const Pose2 truth(3.2, 1.1, 0.05);
  const Pose2 guess = truth * Pose2(0.4, 0.3, 0.1);
  const auto points = scan_at(truth);
  BranchAndBoundOptions rival = with_min_score(0.0);
  rival.excluded_pose = branch_and_bound_search(deep, points, guess, {0.6, 0.15}, rival)->pose;
  rival.excluded_radius_m = 0.3;
  rival.excluded_radius_rad = 0.05;
  const auto pruned = branch_and_bound_search(deep, points, guess, {0.6, 0.15}, rival);
  const auto exhaustive = branch_and_bound_search(flat, points, guess, {0.6, 0.15}, rival);
  ASSERT_TRUE(pruned && exhaustive);
  EXPECT_DOUBLE_EQ(pruned->score, exhaustive->score);
  EXPECT_TRUE(pruned->pose.is_approx(exhaustive->pose, 1e-9)) << pruned->pose << exhaustive->pose;
  const bool outside =
      (pruned->pose.translation() - rival.excluded_pose->translation()).norm() > 0.3 ||
      std::abs(normalize_angle(pruned->pose.theta() - rival.excluded_pose->theta())) > 0.05;
  EXPECT_TRUE(outside) << pruned->pose << " in the excluded region of " << *rival.excluded_pose;
}

// Asked only whether some pose clears the bar, the search answers as the full one does: a pose
// above min_score when the best is, none when the best is not.
TEST(BranchAndBoundSearch, AnyPoseAboveTheBarIsFoundExactlyWhenTheBestClearsIt) {
  const MatchableMap map = office_map();
  const PrecomputationStack stack = stack_of(map, 7);
  const Pose2 truth(4.3, 1.2, 0.2);
  const Pose2 guess = truth * Pose2(0.5, -0.4, -0.1);
  const auto points = scan_at(truth);
  const SearchWindow window{1.0, 0.3};
  const double best =
      branch_and_bound_search(stack, points, guess, window, with_min_score(0.0))->score;
  for (const double bar : {best - 0.2, best - 0.01, best + 0.01}) {
    BranchAndBoundOptions any = with_min_score(bar);
    any.any_above_min_score = true;
    const auto found = branch_and_bound_search(stack, points, guess, window, any);
    EXPECT_EQ(found.has_value(), bar < best) << bar;
    if (found) {
      EXPECT_GT(found->score, bar);
    }
  }
}

TEST(BranchAndBoundSearch, FindsNothingWhereTheScanDoesNotFit) {
  const MatchableMap map = office_map();
  const PrecomputationStack stack = stack_of(map, 7);
  // A scan across the east corridor (its walls run north-south), searched for in the south one
  // (whose walls run east-west) within ±0.2 rad of the wrong heading.
  const auto found = branch_and_bound_search(stack, scan_at(Pose2(17.0, 6.0, 0.0)),
                                             Pose2(9.0, 1.0, 0.0), {0.5, 0.2}, with_min_score(0.6));
  EXPECT_FALSE(found.has_value());
}

TEST(PrecomputationStack, EachLevelBoundsTheLevelBelowOverItsSquare) {
  const MatchableMap map = office_map();
  const PrecomputationStack stack = stack_of(map, 4);
  const auto bounds = map.grid.known_bounds();
  for (int level = 1; level < stack.depth(); ++level) {
    const int width = 1 << level;
    for (int y = bounds->first.y; y <= bounds->second.y; y += 7) {
      for (int x = bounds->first.x; x <= bounds->second.x; x += 5) {
        std::uint8_t most = 0;
        for (int dy = 0; dy < width; ++dy) {
          for (int dx = 0; dx < width; ++dx) most = std::max(most, stack.value(0, x + dx, y + dy));
        }
        ASSERT_EQ(stack.value(level, x, y), most) << level << " " << x << " " << y;
      }
    }
  }
}

}  // namespace
}  // namespace laserslam

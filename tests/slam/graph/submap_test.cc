#include "laserslam/slam/graph/submap.h"

#include <gtest/gtest.h>

#include "support/synthetic_world.h"

namespace laserslam {
namespace {

// Two active submaps, the newer started when the older is half full (Hess et al. 2016, Sec. IV):
// after the first half submap every node goes into two, and the front end always matches against
// the older, which holds at least half a submap.
TEST(ActiveSubmaps, EveryNodeAfterTheFirstHalfGoesIntoTwoSubmaps) {
  ActiveSubmapsOptions options;
  options.nodes_per_submap = 4;
  ActiveSubmaps submaps(options, GridOptions{}, DistanceFieldOptions{}, RangeDataOptions{},
                        InverseSensorModelOptions{});
  EXPECT_EQ(submaps.matching_submap(), nullptr);
  const auto world = testing::SyntheticWorld::office_loop();
  std::vector<std::shared_ptr<const Submap>> finished;
  for (std::size_t node = 0; node < 10; ++node) {
    const Pose2 pose(1.0 + 0.1 * static_cast<double>(node), 1.0, 0.0);
    const LaserScan scan = world.scan(pose, {}, 0.0, node, static_cast<double>(node));
    const SubmapInsertion insertion = submaps.insert(node, scan, pose);
    EXPECT_EQ(insertion.inserted_into.size(), node < 2 ? 1U : 2U) << "node " << node;
    if (insertion.finished) finished.push_back(insertion.finished);
    ASSERT_NE(submaps.matching_submap(), nullptr);
  }
  // Submap k starts at node 2k and holds nodes 2k .. 2k+3; it finishes with its fourth.
  ASSERT_EQ(finished.size(), 4U);
  for (std::size_t k = 0; k < finished.size(); ++k) {
    EXPECT_EQ(finished[k]->id(), k);
    EXPECT_TRUE(finished[k]->finished());
    EXPECT_EQ(finished[k]->nodes(),
              (std::vector<std::size_t>{2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3}));
    EXPECT_TRUE(
        finished[k]->local_pose().is_approx(Pose2(1.0 + 0.2 * static_cast<double>(k), 1.0, 0.0)))
        << "a submap's origin is its first node";
  }
  EXPECT_EQ(submaps.submaps_started(), 5U);
  const Submap* matching = submaps.matching_submap();
  ASSERT_NE(matching, nullptr);
  EXPECT_EQ(matching->id(), 4U) << "the older of the two active ones";
}

TEST(ActiveSubmaps, ASubmapHoldsTheWallsItsScansSaw) {
  ActiveSubmaps submaps({}, GridOptions{}, DistanceFieldOptions{}, RangeDataOptions{},
                        InverseSensorModelOptions{});
  const auto world = testing::SyntheticWorld::office_loop();
  const Pose2 pose(1.0, 1.0, 0.0);
  submaps.insert(0, world.scan(pose, {}, 0.0, 1, 0.0), pose);
  const Submap& submap = *submaps.matching_submap();
  // From (1, 1) facing +x: the beam to the right hits the outer wall y = 0.025 at (1, 0.025),
  // others the top of the box on that wall, x in [1.325, 1.675] at y = 0.325 (walls shifted
  // onto cell centres).
  const OccupancyGrid& grid = submap.grid();
  const auto probability = [&](double x, double y) {
    return grid.probability(grid.cell_of(Eigen::Vector2d(x, y)));
  };
  EXPECT_GT(probability(1.0, 0.025), 0.5) << "right wall";
  EXPECT_GT(probability(1.5, 0.325), 0.5) << "box on the wall";
  EXPECT_LT(probability(1.0, 0.5), 0.5) << "free space the beam crossed";
  EXPECT_LT(probability(1.5, 1.0), 0.5) << "free space the beam crossed";
  EXPECT_FALSE(grid.is_known(grid.cell_of(Eigen::Vector2d(1.0, -1.0)))) << "behind the wall";
}

}  // namespace
}  // namespace laserslam

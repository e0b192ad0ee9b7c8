#include "laserslam/slam/graph/graph_slam.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::DriveOptions;
using testing::SyntheticLog;

struct GraphRun {
  std::vector<Pose2> nodes;             // solved global node poses
  std::vector<std::size_t> node_scans;  // the scan each node was made from
  GraphSlamStatistics statistics;
  std::vector<LoopClosureEvent> closures;
};

// The graph method on a synthetic log: the front end makes nodes, the back end closes loops.
GraphRun run_graph(const SyntheticLog& log, const GraphSlamOptions& options) {
  const ScanMapOptions map;
  LocalSlam front_end(LocalSlamOptions{}, map, MotionSource::kOdometry);
  GraphSlam graph(options, map);
  GraphRun run;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    LocalScan local = front_end.add_scan(log.scans[i], log.scans[i].odometry_pose);
    if (!local.node) continue;
    run.node_scans.push_back(i);
    graph.add_node(std::move(*local.node));
  }
  graph.finish();
  for (std::size_t n = 0; n < graph.node_count(); ++n) run.nodes.push_back(graph.node_pose(n));
  run.statistics = graph.statistics();
  run.closures = graph.loop_closures();
  return run;
}

// Node poses and the true poses at their scans, both moved so that the first node is the origin.
struct Compared {
  Trajectory estimate;
  Trajectory truth;
};
Compared compare(const GraphRun& run, const SyntheticLog& log) {
  Compared c;
  const Pose2 estimate_origin = run.nodes.front().inverse();
  const Pose2 truth_origin = log.truth[run.node_scans.front()].pose.inverse();
  for (std::size_t n = 0; n < run.nodes.size(); ++n) {
    const double t = log.truth[run.node_scans[n]].timestamp_s;
    c.estimate.push_back({t, estimate_origin * run.nodes[n]});
    c.truth.push_back({t, truth_origin * log.truth[run.node_scans[n]].pose});
  }
  return c;
}

double end_error_m(const Compared& c) {
  return (c.estimate.back().pose.translation() - c.truth.back().pose.translation()).norm();
}

// Twice around the office loop (112 m) with odometry 2 % long and turning 5 % too far: the
// front end alone drifts; the second lap's scans are found in the first lap's submaps.
const SyntheticLog& two_laps() {
  static const SyntheticLog log = [] {
    DriveOptions drive;
    drive.step_m = 0.2;
    drive.rotation_step_rad = 0.1;
    drive.odometry_rotation_scale = 1.05;
    const std::vector<Eigen::Vector2d> lap = {{17.0, 1.0}, {17.0, 11.0}, {1.0, 11.0}, {1.0, 1.0}};
    std::vector<Eigen::Vector2d> waypoints = {{1.0, 1.0}};
    for (int k = 0; k < 2; ++k) waypoints.insert(waypoints.end(), lap.begin(), lap.end());
    waypoints.push_back({5.0, 1.0});
    return testing::drive(testing::SyntheticWorld::office_loop(), waypoints, false, drive);
  }();
  return log;
}

TEST(GraphSlam, ClosesTheLoopToWithinACellOfTruth) {
  GraphSlamOptions options;
  options.background = false;
  const GraphRun closed = run_graph(two_laps(), options);
  options.loop_closure.enabled = false;
  const GraphRun open = run_graph(two_laps(), options);
  const Compared with_closures = compare(closed, two_laps());
  const Compared without = compare(open, two_laps());
  EXPECT_GT(closed.statistics.closures_taken, 5U);
  EXPECT_EQ(open.statistics.closures_taken, 0U);
  // 5 cm is one grid cell: over the whole 116 m drive the nodes are within a cell of truth, and
  // the end, seen from the start, within two.
  const double rms_m = testing::aligned_rms_error_m(with_closures.estimate, with_closures.truth);
  EXPECT_LT(rms_m, 0.05);
  EXPECT_LT(end_error_m(with_closures), 0.1);
  // The closures, not the front end, put the nodes in place.
  EXPECT_GT(testing::aligned_rms_error_m(without.estimate, without.truth), 2.0 * rms_m);
  EXPECT_GT(end_error_m(without), 2.0 * end_error_m(with_closures));
}

TEST(GraphSlam, BackgroundOptimisationGivesTheSameResultAsInline) {
  // Jobs are applied a fixed number of nodes after they start, whatever the thread's speed.
  GraphSlamOptions options;
  options.background = true;
  const GraphRun background = run_graph(two_laps(), options);
  options.background = false;
  const GraphRun inline_run = run_graph(two_laps(), options);
  ASSERT_EQ(background.nodes.size(), inline_run.nodes.size());
  for (std::size_t n = 0; n < background.nodes.size(); ++n) {
    ASSERT_TRUE(background.nodes[n].is_approx(inline_run.nodes[n], 1e-12)) << "node " << n;
  }
  EXPECT_EQ(background.statistics.closures_taken, inline_run.statistics.closures_taken);
}

TEST(GraphSlam, TakesNoClosureAlongAFeaturelessCorridor) {
  // Up and down a 30 m corridor with bare walls: every scan matches every stretch of it equally
  // well along the axis, so any closure taken would be a guess. Only geometry across the axis is
  // observable, and no match may move a node along it.
  const auto world = testing::SyntheticWorld::corridor(30.0, 2.05);
  DriveOptions drive;
  drive.step_m = 0.2;
  const SyntheticLog log =
      testing::drive(world, {{-13.0, 0.3}, {13.0, 0.3}, {13.0, -0.3}, {-13.0, -0.3}}, false, drive);
  GraphSlamOptions options;
  options.background = false;
  const GraphRun run = run_graph(log, options);
  const Compared c = compare(run, log);
  for (const LoopClosureEvent& closure : run.closures) {
    // Where the closure put its node, against the truth at that node.
    const Pose2 truth = c.truth[closure.node].pose;
    const Pose2 estimate = c.estimate[closure.node].pose;
    EXPECT_LT((truth.translation() - estimate.translation()).norm(), 0.3)
        << "closure at node " << closure.node << " weight " << closure.weight;
  }
  EXPECT_EQ(run.statistics.closures_taken, 0U) << "ambiguous along the axis";
}

}  // namespace
}  // namespace laserslam

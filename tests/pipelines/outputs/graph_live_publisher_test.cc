#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "laserslam/pipelines/outputs/live_frames.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

// Cells whose values differ between two grids, over both grids' known cells.
std::size_t cells_differing(const OccupancyGrid& a, const OccupancyGrid& b) {
  const auto ab = a.known_bounds();
  const auto bb = b.known_bounds();
  if (!ab || !bb) return ab || bb ? 1 : 0;
  const Cell lo{std::min(ab->first.x, bb->first.x), std::min(ab->first.y, bb->first.y)};
  const Cell hi{std::max(ab->second.x, bb->second.x), std::max(ab->second.y, bb->second.y)};
  std::size_t differing = 0;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) differing += a.value({x, y}) != b.value({x, y});
  }
  return differing;
}

std::size_t known_cells(const OccupancyGrid& grid) {
  const auto bounds = grid.known_bounds();
  if (!bounds) return 0;
  std::size_t known = 0;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) known += grid.is_known({x, y});
  }
  return known;
}

// The graph method's front and back end over a short drive, solved inline every 5 nodes so that
// solutions are applied while it runs, with the publisher after every scan (as the slam job
// wires it) and every frame taken off the feed.
struct LiveRun {
  std::vector<LiveFrame> frames;       // one per scan
  std::vector<std::size_t> solutions;  // the graph's applied solutions after each scan
  std::vector<std::size_t> rebuilds;   // the publisher's rebuilds after each scan
  // The graph's own map (every node at its current pose) after each scan that rebuilt.
  std::vector<std::optional<OccupancyGrid>> graph_maps;
  Trajectory resolved;           // every scan through the graph at the end
  OccupancyGrid last_node_scan;  // the last node's scan alone, at its pose
};

LiveRun run_live(GraphLivePublisher& publisher, const std::function<void()>& after_scan = {},
                 std::size_t pages = 1) {
  testing::DriveOptions drive;
  drive.step_m = 0.2;
  const testing::SyntheticLog log = testing::drive(testing::SyntheticWorld::office_loop(),
                                                   {{1.0, 1.0}, {9.0, 1.0}}, false, drive);
  const ScanMapOptions map;
  GraphSlamOptions back_end;
  back_end.background = false;
  back_end.optimize_every_n_nodes = 5;
  back_end.loop_closure.enabled = false;
  LocalSlam front_end(LocalSlamOptions{}, map, MotionSource::kOdometry);
  GraphSlam graph(back_end, map);
  ScansOnNodes scans;
  LiveFeed feed(0.0);  // every scan is due for a frame
  feed.set_pages(pages);
  LiveRun run;
  for (const LaserScan& scan : log.scans) {
    LocalScan local = front_end.add_scan(scan, scan.odometry_pose);
    if (local.node) graph.add_node(std::move(*local.node));
    scans.add(scan.timestamp_s, local, graph.node_count());
    publisher.publish(feed, graph, scans, MapExportOptions{});
    run.frames.push_back(*feed.wait_frame(std::chrono::milliseconds(0)));
    run.solutions.push_back(graph.statistics().optimizations);
    run.rebuilds.push_back(publisher.rebuilds());
    run.graph_maps.emplace_back();
    if (run.rebuilds.size() == 1 || run.rebuilds.back() != run.rebuilds[run.rebuilds.size() - 2]) {
      run.graph_maps.back() = graph.build_map();
    }
    if (after_scan) after_scan();
  }
  run.resolved = scans.resolve(graph);
  graph.insert_node_scan(graph.node_count() - 1, run.last_node_scan);
  return run;
}

TEST(GraphLivePublisher, ShowsTheNewestScanThroughItsNodesCurrentPose) {
  double now_s = 0.0;
  GraphLivePublisher publisher({}, [&] { return now_s; });
  const LiveRun run = run_live(publisher, [&] { now_s += 0.5; });
  ASSERT_GT(run.solutions.back(), 2U);
  // The last frame's pose is the last scan's pose as the finished trajectory resolves it.
  ASSERT_TRUE(run.frames.back().pose);
  EXPECT_TRUE(run.frames.back().pose->is_approx(run.resolved.back().pose, 1e-12));
  // Every scan's pose reached the page once, in order (recorded, or in a whole trajectory).
  std::size_t poses = 0;
  for (const LiveFrame& frame : run.frames) {
    poses = frame.replaces_poses ? frame.poses.size() : poses + frame.poses.size();
  }
  EXPECT_EQ(poses, run.resolved.size());
}

TEST(GraphLivePublisher, RebuildsTheMapFromTheSolvedNodesAtMostOncePerPeriod) {
  double now_s = 0.0;
  GraphLivePublisher publisher({}, [&] { return now_s; });
  const LiveRun run = run_live(publisher, [&] { now_s += 0.25; });  // 4 scans a second
  // A rebuild follows a newly applied solution, but never within a second of the last one.
  ASSERT_GT(run.rebuilds.back(), 1U);
  std::size_t last_rebuild_scan = 0;
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    if (run.rebuilds[i] == run.rebuilds[i - 1]) continue;
    EXPECT_NE(run.solutions[i], run.solutions[last_rebuild_scan]) << "scan " << i;
    EXPECT_GE(0.25 * static_cast<double>(i - last_rebuild_scan), 1.0) << "scan " << i;
    // The frame after a rebuild carries the whole trajectory as the solution places it, and
    // the map of every node's scan at its solved pose: the graph's own map, cell for cell.
    EXPECT_TRUE(run.frames[i].replaces_poses) << "scan " << i;
    EXPECT_EQ(run.frames[i].poses.size(), i + 1);
    ASSERT_TRUE(run.graph_maps[i]);
    EXPECT_EQ(cells_differing(*run.frames[i].map, *run.graph_maps[i]), 0U) << "scan " << i;
    last_rebuild_scan = i;
  }
}

TEST(GraphLivePublisher, WithoutTimePassingInsertsNodesButNeverRebuilds) {
  GraphLivePublisher publisher({}, [] { return 0.0; });
  const LiveRun run = run_live(publisher);
  EXPECT_GT(run.solutions.back(), 2U);
  EXPECT_EQ(run.rebuilds.back(), 1U);  // the first scan's
  // The map grew node by node all the same: the last node's scan is in it.
  const OccupancyGrid& shown = *run.frames.back().map;
  const auto bounds = run.last_node_scan.known_bounds();
  ASSERT_TRUE(bounds);
  std::size_t missing = 0;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
      missing += run.last_node_scan.is_known({x, y}) && !shown.is_known({x, y});
    }
  }
  EXPECT_EQ(missing, 0U);
  EXPECT_GT(known_cells(shown), known_cells(*run.frames.front().map));
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    EXPECT_FALSE(run.frames[i].replaces_poses) << "scan " << i;
  }
}

TEST(GraphLivePublisher, WhileNoPageWatchesSendsThePosesOnlyAndKeepsNoMap) {
  GraphLivePublisher publisher;
  const LiveRun run = run_live(publisher, {}, 0);
  EXPECT_EQ(publisher.rebuilds(), 0U);
  std::size_t poses = 0;
  for (const LiveFrame& frame : run.frames) {
    EXPECT_FALSE(frame.map);
    EXPECT_FALSE(frame.replaces_poses);
    poses += frame.poses.size();
  }
  EXPECT_EQ(poses, run.resolved.size());
  ASSERT_TRUE(run.frames.back().pose);
  EXPECT_TRUE(run.frames.back().pose->is_approx(run.resolved.back().pose, 1e-12));
}

}  // namespace
}  // namespace laserslam

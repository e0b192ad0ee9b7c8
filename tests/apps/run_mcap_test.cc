// The run.mcap every mapping command writes beside its PNGs, read back with laserslam's own MCAP
// reader and CDR decoder: the final /map is map.pgm (size, origin, cell by cell), /trajectory and
// tf map → base_link are trajectory.tum, every scan is on /scan, and during a long run /map also
// holds the map as it had grown, at a bounded rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/run_mcap_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::DecodedRun;
using testing::read_run_mcap;
using testing::run_cli;
using testing::TemporaryDirectory;

constexpr int kScans = 80;
constexpr double kScanPeriod_s = 0.25;

// The range from (x, y) along `angle` to the walls of a 6 m x 4 m room centred on the origin.
double room_range(double x, double y, double angle) {
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  double range = 30.0;
  if (std::abs(dx) > 1e-9) range = std::min(range, ((dx > 0 ? 3.0 : -3.0) - x) / dx);
  if (std::abs(dy) > 1e-9) range = std::min(range, ((dy > 0 ? 2.0 : -2.0) - y) / dy);
  return range;
}

// A robot driving once round a circle of 1 m radius in the room: FLASER lines (181 beams over
// 180°) whose logged laser pose and odometry are the true pose, scan k at 0.25 k + 0.1 s.
std::string room_log(int scans) {
  std::string text = "PARAM robot_front_laser_max 30 nohost 0\n";
  for (int k = 0; k < scans; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kScans;
    const double x = std::cos(a);
    const double y = std::sin(a);
    const double theta = std::remainder(a + std::numbers::pi / 2.0, 2.0 * std::numbers::pi);
    const std::string pose =
        std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(theta);
    text += "FLASER 181";
    for (int i = 0; i < 181; ++i) {
      const double beam = -std::numbers::pi / 2.0 + i * std::numbers::pi / 180.0;
      text += " " + std::to_string(room_range(x, y, theta + beam));
    }
    text += " " + pose + " " + pose + " " + std::to_string(k * kScanPeriod_s + 0.1) + " h 0\n";
  }
  return text;
}

// The scan after which the i-th snapshot was taken, from its stamp.
int scan_index_at(double stamp_s) {
  return static_cast<int>(std::lround((stamp_s - 0.1) / kScanPeriod_s));
}

// The first `maps` maps on /map come in time order, each knowing at least the cells of the one
// before.
void expect_growing(const DecodedRun& run, std::size_t maps) {
  ASSERT_LE(maps, run.maps.size());
  for (std::size_t i = 1; i < maps; ++i) {
    EXPECT_GT(run.maps[i].stamp_s, run.maps[i - 1].stamp_s) << "map " << i;
    EXPECT_GE(run.maps[i].known_cells(), run.maps[i - 1].known_cells()) << "map " << i;
  }
}

class RunMcapTest : public ::testing::Test {
 protected:
  void SetUp() override { testing::write_text_file(dir_ / "room.log", room_log(kScans)); }
  std::string log() const { return (dir_ / "room.log").string(); }

  TemporaryDirectory dir_;
};

TEST_F(RunMcapTest, MapWritesTheFinalMapTrajectoryScansAndSnapshotsOfTheGrowingMap) {
  const std::string out = (dir_ / "out").string();
  // Snapshots every 5.05 s of log time from the first scan (0.1 s): after the first scans at or
  // past 5.15, 10.2 and 15.25 s, i.e. scans 21, 41 and 61 (at 5.35, 10.35, 15.35 s).
  const auto result = run_cli({"map", "--log", log(), "--out", out, "--quiet", "--set",
                               "run_mcap.map_snapshot_interval_s=5.05"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const DecodedRun run = read_run_mcap(dir_ / "out" / "run.mcap");
  EXPECT_EQ(run.messages.at("/scan"), static_cast<std::size_t>(kScans));
  EXPECT_EQ(run.messages.at("/odom"), static_cast<std::size_t>(kScans));
  EXPECT_EQ(run.map_to_base.size(), static_cast<std::size_t>(kScans));
  testing::expect_path_matches_tum(run, dir_ / "out" / "trajectory.tum");
  ASSERT_EQ(run.maps.size(), 4U);
  testing::expect_grid_matches_map_files(run.maps.back(), dir_ / "out");
  EXPECT_NEAR(run.maps.back().stamp_s, (kScans - 1) * kScanPeriod_s + 0.1, 1e-6);
  expect_growing(run, run.maps.size());

  // Each snapshot is the map of the scans up to its own: what `map` makes of the log cut there.
  const int expected_scans[] = {21, 41, 61};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scan_index_at(run.maps[i].stamp_s), expected_scans[i]) << "snapshot " << i;
    const std::string name = "cut" + std::to_string(i);
    testing::write_text_file(dir_ / (name + ".log"), room_log(expected_scans[i] + 1));
    ASSERT_EQ(run_cli({"map", "--log", (dir_ / (name + ".log")).string(), "--out",
                       (dir_ / name).string(), "--quiet", "--set", "run_mcap.enabled=false"})
                  .exit_code,
              0);
    EXPECT_FALSE(std::filesystem::exists(dir_ / name / "run.mcap"));
    SCOPED_TRACE("snapshot " + std::to_string(i));
    testing::expect_grid_matches_map_files(run.maps[i], dir_ / name);
  }
}

TEST_F(RunMcapTest, SnapshotsAreBoundedInNumber) {
  // Every second would give 19 snapshots; at most 3 are spread over the run's 19.75 s at
  // 19.75 / 4 s: after the first scans past 5.04, 9.98 and 14.91 s (scans 20, 40, 60).
  const auto result =
      run_cli({"map", "--log", log(), "--out", (dir_ / "out").string(), "--quiet", "--set",
               "run_mcap.map_snapshot_interval_s=1", "--set", "run_mcap.max_map_snapshots=3"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const DecodedRun run = read_run_mcap(dir_ / "out" / "run.mcap");
  ASSERT_EQ(run.maps.size(), 4U);
  EXPECT_EQ(scan_index_at(run.maps[0].stamp_s), 20);
  EXPECT_EQ(scan_index_at(run.maps[1].stamp_s), 40);
  EXPECT_EQ(scan_index_at(run.maps[2].stamp_s), 60);
  testing::expect_grid_matches_map_files(run.maps.back(), dir_ / "out");
}

TEST_F(RunMcapTest, SlamAndLocalizeWriteTheirMapAndTrajectory) {
  const std::string slam_out = (dir_ / "slam").string();
  const auto slam = run_cli({"slam", "--log", log(), "--out", slam_out, "--particles", "4",
                             "--quiet", "--set", "run_mcap.map_snapshot_interval_s=5.05"});
  ASSERT_EQ(slam.exit_code, 0) << slam.error;
  const DecodedRun run = read_run_mcap(dir_ / "slam" / "run.mcap");
  EXPECT_EQ(run.messages.at("/scan"), static_cast<std::size_t>(kScans));
  EXPECT_EQ(run.map_to_base.size(), static_cast<std::size_t>(kScans));
  testing::expect_path_matches_tum(run, dir_ / "slam" / "trajectory.tum");
  ASSERT_EQ(run.maps.size(), 4U);  // snapshots after scans 21, 41, 61, then the final map
  testing::expect_grid_matches_map_files(run.maps.back(), dir_ / "slam");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scan_index_at(run.maps[i].stamp_s), 21 + 20 * i) << "snapshot " << i;
  }
  // The snapshots insert every scan at the final trajectory's poses; the filter's own map (the
  // final one) holds the scans of its updates, so it is not compared with them.
  expect_growing(run, 3);

  const auto localize =
      run_cli({"localize", "--map", slam_out + "/map.yaml", "--log", log(), "--out",
               (dir_ / "localize").string(), "--particles", "4", "--quiet"});
  ASSERT_EQ(localize.exit_code, 0) << localize.error;
  const DecodedRun localized = read_run_mcap(dir_ / "localize" / "run.mcap");
  EXPECT_EQ(localized.messages.at("/scan"), static_cast<std::size_t>(kScans));
  testing::expect_path_matches_tum(localized, dir_ / "localize" / "trajectory.tum");
  ASSERT_EQ(localized.maps.size(), 1U);  // the fixed map only
  testing::expect_grid_matches_map_files(localized.maps.back(), dir_ / "localize", "localization");
}

TEST_F(RunMcapTest, ABadSnapshotOptionIsRefusedBeforeAnyOutput) {
  const auto result = run_cli({"map", "--log", log(), "--out", (dir_ / "out").string(), "--set",
                               "run_mcap.map_snapshot_interval_s=-1"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.error.find("run_mcap.map_snapshot_interval_s"), std::string::npos)
      << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

}  // namespace
}  // namespace laserslam

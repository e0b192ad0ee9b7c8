// `laserslam map` and `laserslam info` end to end: outputs read back, quiet when piped, progress
// on a terminal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/grid/map_export.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/metrics.h"
#include "laserslam/io/tum_file.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;

// A robot driving along the x axis in a corridor with walls at y = ±3.025, the middle of a row of
// 5 cm cells (FLASER lines).
std::string corridor_log(int scans) {
  std::string text = "PARAM robot_front_laser_max 30 nohost 0\n";
  for (int k = 0; k < scans; ++k) {
    const double x = 0.1 * k;
    text += "ODOM " + std::to_string(x) + " 0 0 0.5 0 0 " + std::to_string(k * 0.2) + " h 0\n";
    text += "FLASER 181";
    for (int i = 0; i < 181; ++i) {
      const double a = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
      const double s = std::abs(std::sin(a));
      const double range = s > 1e-6 ? std::min(3.025 / s, 30.0) : 30.0;  // 30: no-return
      text += " " + std::to_string(range);
    }
    text += " " + std::to_string(x) + " 0 0 " + std::to_string(x) + " 0 0 " +
            std::to_string(k * 0.2 + 0.1) + " h 0\n";
  }
  return text;
}

TEST(MapCommand, WritesMapServerFilesTrajectoryAndMetrics) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "corridor.log", corridor_log(40));
  const auto result =
      run_cli({"map", "--log", (dir / "corridor.log").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_EQ(result.error, "") << "no progress output when stderr is not a terminal";
  EXPECT_NE(result.output.find("40 scans"), std::string::npos) << result.output;

  const MapYaml yaml = read_map_yaml(dir / "out" / "map.yaml");
  EXPECT_DOUBLE_EQ(yaml.resolution_m, 0.05);
  const GrayImage pgm = read_pgm(dir / "out" / yaml.image);
  EXPECT_GT(pgm.width, 4.0 / 0.05);
  const OccupancyGrid grid = read_map(dir / "out" / "map.yaml");
  // The walls at y = ±3.025 are occupied, the corridor between them free.
  const MapExportOptions states;
  EXPECT_EQ(cell_state(grid, grid.cell_of({2.0, 3.025}), states), CellState::kOccupied);
  EXPECT_EQ(cell_state(grid, grid.cell_of({2.0, -3.025}), states), CellState::kOccupied);
  EXPECT_EQ(cell_state(grid, grid.cell_of({2.0, 0.5}), states), CellState::kFree);
  EXPECT_EQ(read_png_rgb(dir / "out" / "map.png").width, pgm.width);

  const Trajectory trajectory = read_tum(dir / "out" / "trajectory.tum");
  ASSERT_EQ(trajectory.size(), 40U);
  EXPECT_NEAR(trajectory.back().pose.x(), 3.9, 1e-6);
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_DOUBLE_EQ(metrics.number("scans"), 40.0);
  EXPECT_DOUBLE_EQ(metrics.number("beams"), 40.0 * 181.0);
  EXPECT_GT(metrics.number("occupied_cells"), 2 * 3.9 / 0.05);
}

TEST(MapCommand, ShowsProgressOnATerminal) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  TemporaryDirectory dir;
  testing::write_text_file(dir / "corridor.log", corridor_log(200));
  // script(1) runs the command with a pseudo-terminal as its stdout/stderr.
  const std::string command = "script -qec \"" + testing::cli_path().string() + " map --log " +
                              (dir / "corridor.log").string() + " --out " + (dir / "out").string() +
                              "\" /dev/null > " + (dir / "tty.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string tty = testing::read_text_file(dir / "tty.txt");
  EXPECT_NE(tty.find("mapping: "), std::string::npos) << tty;
  EXPECT_NE(tty.find("scans/s"), std::string::npos) << tty;
}

TEST(InfoCommand, ReportsCountsGeometryAndPathLength) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "corridor.log", corridor_log(11) + "NEFF 3\n");
  const auto result = run_cli({"info", "--log", (dir / "corridor.log").string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("laser      11"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("NEFF         1 (unknown type, skipped)"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("181 beams, -90.00..90.00 deg step 1.000 deg, range max 30.00 m"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("odometry path length: 1.00 m"), std::string::npos) << result.output;
  const auto json = run_cli({"info", "--log", (dir / "corridor.log").string(), "--json"});
  EXPECT_NE(json.output.find("\"odometry_path_length_m\": 1.0"), std::string::npos) << json.output;
}

// A text file that is no laser log (notes, a password file) is refused in one line naming it, as
// a binary one is (tests/apps/ros2_bad_input_test.cc), instead of listing its words as unknown
// message types.
TEST(InfoCommand, RefusesATextFileThatIsNoLaserLog) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "notes.txt", "# shopping\nmilk 2\nbread 1\n");
  const auto result = run_cli({"info", "--log", (dir / "notes.txt").string()});
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.output, "");
  EXPECT_EQ(result.error, "laserslam: error: " + (dir / "notes.txt").string() +
                              ": not a laser log: no line is a CARMEN message (FLASER, "
                              "ROBOTLASER1, ODOM, ...), and it is no ROS 1 or ROS 2 bag\n");
}

TEST(Cli, EverySubcommandHasHelp) {
  const auto top = run_cli({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  for (const std::string command : {"info", "map"}) {
    EXPECT_NE(top.output.find(command), std::string::npos);
    const auto help = run_cli({command, "--help"});
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.output.find("--log"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace laserslam

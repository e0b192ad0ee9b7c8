// Inputs found by the fuzz targets (fuzz/regressions/slam_state, lawn_input): counts and indices
// a state file announces but cannot hold, a scenario.yaml of the wrong shape. Each must end in a
// one-line InputError naming the file and field.
#include <gtest/gtest.h>

#include <string>

#include "laserslam/common/error.h"
#include "laserslam/pipelines/lawn/lawn_truth.h"
#include "laserslam/pipelines/slam/slam_state.h"
#include "support/input_error.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::input_error_of;
using testing::TemporaryDirectory;

std::string state_header(const std::string& tiles, const std::string& trajectory) {
  return "LASERSLAM-STATE 1\nresolution_m 0.05\nmotion_source none\nlaser_sensor FLASER\n"
         "scans 1\nupdates 1\npose 0 0 0\nodometry none\ntiles " +
         tiles + "\ntrajectory " + trajectory + "\nend\n";
}

TEST(SlamState, CountsBeyondTheFileAreCutShortNotAllocated) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "poses.lss", state_header("0", "18446744073709551615"));
  EXPECT_EQ(input_error_of([&] { read_slam_state(dir / "poses.lss"); }),
            (dir / "poses.lss").string() + ":11: trajectory: state file cut short");
  testing::write_text_file(dir / "tiles.lss", state_header("4000000000", "0"));
  EXPECT_EQ(input_error_of([&] { read_slam_state(dir / "tiles.lss"); }),
            (dir / "tiles.lss").string() + ":11: tiles: state file cut short");
}

TEST(SlamState, TileIndexBeyondTheCellRangeIsAnError) {
  TemporaryDirectory dir;
  std::string bytes = state_header("1", "0");
  bytes += std::string("\xff\xff\xff\x7f\0\0\0\0", 8);  // tile x = 2^31 - 1: x * 64 overflows int
  bytes += std::string(2 * 64 * 64, '\0');
  testing::write_text_file(dir / "far.lss", bytes);
  EXPECT_EQ(input_error_of([&] { read_slam_state(dir / "far.lss"); }),
            (dir / "far.lss").string() + ":11: tiles: tile index out of range");
}

TEST(SlamState, TilesFarApartAreAnErrorNotAHugeTileTable) {
  TemporaryDirectory dir;
  std::string bytes = state_header("2", "0");
  const std::string cells(2 * 64 * 64, '\0');
  bytes += std::string("\0\0\0\0\0\0\0\0", 8) + cells;              // tile (0, 0)
  bytes += std::string("\xfe\xff\xff\xff\0\xff\xff\0", 8) + cells;  // tile (-2, 16776960)
  testing::write_text_file(dir / "apart.lss", bytes);
  EXPECT_EQ(input_error_of([&] { read_slam_state(dir / "apart.lss"); }),
            (dir / "apart.lss").string() + ":11: tiles: the tiles span more than 2^24 tiles");
}

TEST(LawnScenario, AValueWhereAMapBelongsIsAnError) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "scenario.yaml", "sensors: 5\n");
  EXPECT_EQ(input_error_of([&] { read_lawn_scenario(dir.path()); }),
            (dir / "scenario.yaml").string() + ":1: operator[] call on a scalar (key: \"gps\")");
}

}  // namespace
}  // namespace laserslam

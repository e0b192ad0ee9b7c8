// state.lss: what `laserslam slam --resume` continues from. Round trip exact; bad files named.
#include "laserslam/pipelines/slam/slam_state.h"

#include <gtest/gtest.h>

#include <fstream>

#include "laserslam/common/error.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;

SlamState example_state() {
  SlamState state;
  state.pose = Pose2(1.5, -2.25, 0.75);
  state.odometry = Pose2(10.0, 3.0, -1.0);
  state.motion_source = "odometry";
  state.laser_sensor = "FLASER";
  state.scans = 120;
  state.updates = 31;
  state.trajectory = {{100.125, Pose2(0.0, 0.0, 0.0)}, {100.25, Pose2(1.5, -2.25, 0.75)}};
  state.grid = OccupancyGrid(GridOptions{});
  state.grid.set_probability({3, 4}, 0.9);
  state.grid.set_probability({-70, 130}, 0.2);
  return state;
}

TEST(SlamState, RoundTripIsExact) {
  TemporaryDirectory dir;
  const SlamState state = example_state();
  write_slam_state(dir / "state.lss", state);
  const SlamState read = read_slam_state(dir / "state.lss");
  EXPECT_TRUE(read.pose.is_approx(state.pose, 0.0));
  ASSERT_TRUE(read.odometry.has_value());
  EXPECT_TRUE(read.odometry->is_approx(*state.odometry, 0.0));
  EXPECT_EQ(read.motion_source, "odometry");
  EXPECT_EQ(read.laser_sensor, "FLASER");
  EXPECT_EQ(read.scans, 120U);
  EXPECT_EQ(read.updates, 31U);
  ASSERT_EQ(read.trajectory.size(), 2U);
  EXPECT_EQ(read.trajectory[1].timestamp_s, 100.25);
  EXPECT_EQ(read.grid.value({3, 4}), state.grid.value({3, 4}));
  EXPECT_EQ(read.grid.value({-70, 130}), state.grid.value({-70, 130}));
  EXPECT_EQ(read.grid.value({0, 0}), state.grid.value({0, 0}));
  EXPECT_EQ(read.grid.allocated_tile_count(), state.grid.allocated_tile_count());
}

TEST(SlamState, BadFilesAreNamedWithTheField) {
  TemporaryDirectory dir;
  const auto error_of = [](const std::filesystem::path& path) -> InputError {
    try {
      read_slam_state(path);
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "no error for " << path;
    return InputError("", 0, "", "");
  };
  EXPECT_NE(std::string(error_of(dir / "none.lss").what()).find("no such state file"),
            std::string::npos);

  testing::write_text_file(dir / "text.lss", "hello\n");
  const InputError not_state = error_of(dir / "text.lss");
  EXPECT_EQ(not_state.field(), "header");
  EXPECT_NE(std::string(not_state.what()).find("text.lss"), std::string::npos);

  // A good file cut short in its binary part.
  write_slam_state(dir / "good.lss", example_state());
  const std::string bytes = testing::read_text_file(dir / "good.lss");
  {
    std::ofstream cut(dir / "cut.lss", std::ios::binary);
    cut << bytes.substr(0, bytes.size() - 20);
  }
  EXPECT_NE(std::string(error_of(dir / "cut.lss").what()).find("cut short"), std::string::npos);
}

}  // namespace
}  // namespace laserslam

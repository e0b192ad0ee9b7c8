// SLAM state files (pipelines/slam/slam_state, `slam --resume`).
#include "laserslam/pipelines/slam/slam_state.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  SlamState state;
  state.pose = Pose2(1.0, 2.0, 0.5);
  state.odometry = Pose2(0.5, 0.5, 0.1);
  state.motion_source = "odometry";
  state.laser_sensor = "FLASER";
  state.scans = 2;
  state.updates = 1;
  state.trajectory = {{1.0, {0.0, 0.0, 0.0}}, {2.0, {1.0, 2.0, 0.5}}};
  state.grid.set_probability({3, 4}, 0.9);
  state.grid.set_probability({-70, 2}, 0.2);
  write_slam_state(seeds.path("two_tiles.lss"), state);
  SlamState empty;
  empty.motion_source = "none";
  empty.laser_sensor = "/scan";
  write_slam_state(seeds.path("empty.lss"), empty);
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  laserslam::fuzz::parse_input_file(
      "state.lss", data, size, [](const auto& path) { (void)laserslam::read_slam_state(path); });
  return 0;
}

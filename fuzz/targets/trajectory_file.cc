// Trajectory files (eval/trajectory_file): a TUM file or a laser log, told apart by content, and
// both log poses.
#include "laserslam/eval/trajectory_file.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  seeds.add("handmade.tum", "1.0 1 2 0 0 0 0 1\n2.0 2 2 0 0 0 0.7071 0.7071\n");
  seeds.add("handmade.log",
            "FLASER 3 1 2 3 0.1 0.2 0.3 1.1 2.1 0.4 5.0 host 5.0\n"
            "FLASER 3 1 2 3 0.2 0.2 0.3 1.2 2.1 0.4 5.1 host 5.1\n");
  if (const auto path = seeds.dataset("intel/intel-corrected.log.gz")) {
    seeds.add("intel-corrected.sample.log", sample_lines(*path, 3));
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto path = fuzz::write_input("trajectory", {reinterpret_cast<const char*>(data), size});
  for (const LogPose pose : {LogPose::kLogged, LogPose::kOdometry}) {
    fuzz::parse_or_reject([&] {
      TrajectoryFileOptions options;
      options.log_pose = pose;
      (void)read_trajectory_file(path, options);
    });
  }
  return 0;
}

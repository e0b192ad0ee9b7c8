// The lawn job's input folder (pipelines/lawn/lawn_input, pipelines/lawn/lawn_truth
// read_lawn_scenario): laser.log, separator, gps.log, separator, imu.log, separator, scenario.yaml;
// a file the input does not reach is absent from the folder.
#include "laserslam/pipelines/lawn/lawn_input.h"

#include "fuzz/support/fuzz_support.h"
#include "laserslam/pipelines/lawn/lawn_truth.h"

namespace laserslam::fuzz {
namespace {

constexpr const char* kFiles[] = {"laser.log", "gps.log", "imu.log", "scenario.yaml"};

}  // namespace

void write_seeds(SeedWriter& seeds) {
  const std::string laser =
      "GIMBAL 0.0 10.0 host 10.0\n"
      "FLASER 3 1 2 3 0 0 0 0 0 0 10.1 host 10.1\n"
      "GIMBAL 0.3 10.15 host 10.15\n"
      "FLASER 3 1.5 2 2.5 0.1 0 0 0.1 0 0 10.2 host 10.2\n";
  const std::string gps =
      "NMEAGGA 1 0 47.5 N 11.5 E 4 9 0.8 500 500 47 0 0 10.05 host 10.05\n"
      "NMEAGGA 1 0 47.500001 N 11.500001 E 4 9 0.8 500 500 47 0 0 10.25 host 10.25\n";
  const std::string imu =
      "IMU 0 0 9.81 1 0 0 0 0 0 0 0 0 0.01 10.0 host 10.0\n"
      "IMU 0 0 9.81 1 0 0 0 0 0 0 0 0 0.01 10.1 host 10.1\n";
  const std::string scenario =
      "sensors:\n  gps:\n    origin_lat_lon_alt: [47.5, 11.5, 500]\n"
      "dimensions:\n  table:\n    top_size_m: [1.6, 0.9]\n    center_m: [6, 7]\n    yaw_deg: 90\n"
      "  flower_bed:\n    size_m: [2, 1]\n    center_m: [11, 5]\n    yaw_deg: 45\n";
  seeds.add("folder", join_files({laser, gps, imu, scenario}));
  seeds.add("laser_only", laser + gps + imu);
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto parts = fuzz::split_files({reinterpret_cast<const char*>(data), size}, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    if (i < parts.size()) {
      fuzz::write_input(fuzz::kFiles[i], parts[i]);
    } else {
      fuzz::remove_input(fuzz::kFiles[i]);
    }
  }
  fuzz::parse_or_reject([&] { (void)read_lawn_input(fuzz::scratch_dir(), LawnInputOptions{}); });
  fuzz::parse_or_reject([&] { (void)read_lawn_scenario(fuzz::scratch_dir()); });
  return 0;
}

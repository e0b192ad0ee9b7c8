// metadata.yaml of a rosbag2 bag folder (io/rosbag2_metadata, yaml_file): versions 1-9 as ros2
// bag record writes them.
#include "laserslam/io/rosbag2_metadata.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  // Recorded by ros2 bag record (Foxy's version 4 and later ones), MCAP and sqlite3.
  for (const char* bag : {"talker_mcap", "talker_sqlite3", "cdr_test_mcap", "cdr_test_sqlite3"}) {
    const auto path = seeds.dataset(std::string("ros2/rosbag2/") + bag + "/metadata.yaml");
    if (path) seeds.add(std::string(bag) + ".yaml", read_bytes(*path));
  }
  // Version 9 (Jazzy): per-file entries, type description hashes, custom data, split files.
  seeds.add("version9.yaml", R"(rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 151137181
  starting_time:
    nanoseconds_since_epoch: 1586406456763032325
  message_count: 7
  topics_with_message_count:
    - topic_metadata:
        name: /scan
        type: sensor_msgs/msg/LaserScan
        serialization_format: cdr
        offered_qos_profiles:
          - history: keep_last
            depth: 10
        type_description_hash: RIHS01_abcdef
      message_count: 7
  compression_format: zstd
  compression_mode: FILE
  relative_file_paths:
    - run_0.mcap.zstd
    - run_1.mcap.zstd
  files:
    - path: run_0.mcap.zstd
      starting_time:
        nanoseconds_since_epoch: 1586406456763032325
      duration:
        nanoseconds: 100000000
      message_count: 4
    - path: run_1.mcap.zstd
      starting_time:
        nanoseconds_since_epoch: 1586406456863032325
      duration:
        nanoseconds: 51137181
      message_count: 3
  custom_data:
    robot: wheelchair
  ros_distro: jazzy
)");
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  fuzz::parse_or_reject([&] {
    (void)parse_rosbag2_metadata("metadata.yaml", {reinterpret_cast<const char*>(data), size});
  });
  return 0;
}

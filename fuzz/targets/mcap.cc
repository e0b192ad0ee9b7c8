// ROS 2 MCAP bags (io/mcap_file, mcap_stream, mcap_record_parser, bag_compression,
// mcap_storage, ros_msg_schema, cdr_message, ros2_messages, ros2_bag_reader, bag_measurements):
// header and footer, records, chunks, indexes, summary, then every message of the topics read
// as measurements, decoded by the bag's own schemas.
#include <fstream>
#include <nlohmann/json.hpp>

#include "fuzz/support/fuzz_support.h"
#include "io/mcap_conformance_rebuild.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/mcap_storage.h"
#include "laserslam/io/mcap_writer.h"
#include "laserslam/io/ros2_bag_reader.h"
#include "laserslam/io/ros2_log_writer.h"

namespace laserslam::fuzz {
namespace {

// A few measurements of every kind the ROS 2 writer knows: scans with odometry, IMU, GPS.
std::vector<Measurement> synthetic_measurements() {
  std::vector<Measurement> measurements;
  for (int k = 0; k < 3; ++k) {
    const double t = 100.0 + 0.1 * k;
    LaserScan scan;
    scan.timestamp_s = t;
    scan.sensor = "FLASER";
    scan.angle_min_rad = -1.5;
    scan.angle_increment_rad = 0.5;
    scan.range_max_m = 30.0;
    scan.ranges_m = {1.0F, 2.0F, 0.0F, 3.0F, 4.0F, 5.0F, 6.0F};
    scan.intensities = {10.0F, 20.0F, 0.0F, 30.0F, 40.0F, 50.0F, 60.0F};
    scan.odometry_pose = Pose2(0.1 * k, 0.0, 0.05 * k);
    scan.laser_offset = Pose2(0.2, 0.0, 0.0);
    measurements.emplace_back(scan);
    ImuSample imu;
    imu.timestamp_s = t + 0.01;
    imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * k, Eigen::Vector3d::UnitZ()));
    imu.linear_acceleration_mps2 = {0.0, 0.0, 9.81};
    measurements.emplace_back(imu);
    GpsFix fix;
    fix.timestamp_s = t + 0.02;
    fix.latitude_deg = 48.1 + 1e-6 * k;
    fix.longitude_deg = 11.5;
    fix.altitude_m = 520.0;
    measurements.emplace_back(fix);
  }
  return measurements;
}

std::vector<Measurement> first_measurements(const std::filesystem::path& log, std::size_t scans) {
  std::vector<Measurement> measurements;
  CarmenReader reader(log.string());
  std::size_t seen = 0;
  while (seen < scans) {
    auto measurement = reader.next();
    if (!measurement) break;
    seen += std::holds_alternative<LaserScan>(*measurement) ? 1 : 0;
    measurements.push_back(std::move(*measurement));
  }
  return measurements;
}

// As `laserslam convert` writes them: zstd chunks (small ones here, so that there are several),
// message indexes, full summary.
void write_mcap(const std::filesystem::path& path, const std::vector<Measurement>& measurements) {
  AtomicFile file(path);
  mcap::WriterOptions options;
  options.chunk_bytes = 2048;
  mcap::Writer writer(file.stream(), options);
  Ros2LogWriter out(writer);
  for (const Measurement& measurement : measurements) out.write(measurement);
  writer.finish();
  file.commit();
}

// The MCAP conformance suite's files, laid out again from their .json (the suite's .mcap in
// ../shared are Git LFS pointers): every record type, chunked or not, with and without indexes,
// summary and padding.
void add_conformance_files(SeedWriter& seeds) {
  const auto one_file = seeds.dataset("ros2/mcap-conformance/NoData/NoData.json");
  if (!one_file) return;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(one_file->parent_path().parent_path())) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const auto expected = nlohmann::json::parse(in, nullptr, false);
    if (expected.is_discarded()) continue;
    seeds.add("conformance_" + entry.path().stem().string() + ".mcap",
              testing::rebuild_conformance_file(expected));
  }
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  write_mcap(seeds.path("synthetic.mcap"), synthetic_measurements());
  for (const char* log : {"intel/intel.raw.clf.gz", "csail/mit-csail.clf.gz"}) {
    const auto path = seeds.dataset(log);
    if (!path) continue;
    const std::string name = path->filename().string();
    write_mcap(seeds.path(name.substr(0, name.find('.')) + ".mcap"), first_measurements(*path, 3));
  }
  // Written by ros2 bag record (rosbag2's test data): std_msgs, rcl_interfaces, test_msgs.
  for (const char* bag :
       {"ros2/rosbag2/talker_mcap/talker.mcap", "ros2/rosbag2/cdr_test_mcap/cdr_test_0.mcap"}) {
    if (const auto path = seeds.dataset(bag))
      seeds.add(path->filename().string(), read_bytes(*path));
  }
  add_conformance_files(seeds);
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::parse_or_reject([&] {
    Ros2BagReader reader(std::make_unique<McapStorage>("input.mcap", bytes), {}, {}, {});
    (void)reader.topics();
    while (reader.next()) {
    }
    (void)reader.statistics();
  });
  return 0;
}

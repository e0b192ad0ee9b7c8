// ROS 2 message definitions and CDR (io/ros_msg_schema, cdr_message, ros2_messages). Byte 0
// picks the definition: one of the standard ones laserslam reads and writes (ros2_definitions),
// then the rest is a serialised message, decoded and, for the types laserslam reads, turned into
// its measurement structs; or (the last choice) a definition carried in the input, as a bag
// carries one: type name, --8<--, ros2msg text, --8<--, the message.
#include "fuzz/support/fuzz_support.h"
#include "laserslam/common/error.h"
#include "laserslam/io/cdr_writer.h"
#include "laserslam/io/mcap_storage.h"
#include "laserslam/io/ros2_definitions.h"
#include "laserslam/io/ros2_message_writer.h"
#include "laserslam/io/ros2_messages.h"

namespace laserslam::fuzz {
namespace {

constexpr const char* kTypes[] = {
    "sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry",     "tf2_msgs/msg/TFMessage",
    "sensor_msgs/msg/Imu",       "sensor_msgs/msg/NavSatFix", "nav_msgs/msg/OccupancyGrid",
    "nav_msgs/msg/Path",
};
constexpr std::size_t kTypeCount = std::size(kTypes);
constexpr std::size_t kOwnSchema = kTypeCount;  // byte 0 % (kTypeCount + 1)

// The schemas are parsed once: the standard ones are not what this target mutates.
const MsgSchema& standard_schema(std::size_t type) {
  static const std::vector<std::unique_ptr<MsgSchema>> schemas = [] {
    std::vector<std::unique_ptr<MsgSchema>> parsed;
    for (const char* name : kTypes) {
      parsed.push_back(std::make_unique<MsgSchema>(name, ros2_definition(name)));
    }
    return parsed;
  }();
  return *schemas[type];
}

void to_measurement_structs(std::size_t type, const MsgValue& message) {
  switch (type) {
    case 0:
      (void)laser_scan_from(message);
      break;
    case 1:
      (void)odometry_from(message);
      break;
    case 2:
      (void)tf_message_from(message);
      break;
    case 3:
      (void)imu_from(message);
      break;
    case 4:
      (void)nav_sat_fix_from(message);
      break;
    default:
      break;
  }
}

std::string with_choice(std::size_t choice, std::string_view rest) {
  return std::string(1, static_cast<char>(choice)) + std::string(rest);
}

std::string own_schema(std::string_view type, std::string_view text, std::string_view message) {
  return with_choice(kOwnSchema,
                     join_files({std::string(type), std::string(text), std::string(message)}));
}

// A message of every standard type, as laserslam's ROS 2 writer encodes it.
void add_standard_messages(SeedWriter& seeds) {
  LaserScan scan;
  scan.timestamp_s = 100.25;
  scan.angle_min_rad = -1.5;
  scan.angle_increment_rad = 0.5;
  scan.range_max_m = 30.0;
  scan.ranges_m = {1.0F, 2.0F, 0.0F, 3.0F, 4.0F, 5.0F, 6.0F};
  scan.intensities = {1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F, 7.0F};
  seeds.add("laser_scan", with_choice(0, encode_laser_scan(scan, "laser")));
  Odometry odometry;
  odometry.timestamp_s = 100.0;
  odometry.pose = Pose2(1.0, 2.0, 0.3);
  seeds.add("odometry", with_choice(1, encode_odometry(odometry, "odom", "base_link")));
  FrameTransform mount{100.0, "base_link", "laser", Eigen::Isometry3d::Identity()};
  seeds.add("tf", with_choice(2, encode_tf_message({mount, mount})));
  ImuSample imu;
  imu.orientation = Eigen::Quaterniond::Identity();
  seeds.add("imu", with_choice(3, encode_imu(imu, "imu")));
  seeds.add("nav_sat_fix", with_choice(4, encode_nav_sat_fix(GpsFix{}, "gps")));
  OccupancyGridMessage grid;
  grid.width = 3;
  grid.height = 2;
  grid.data = {-1, 0, 100, 50, -1, 0};
  seeds.add("occupancy_grid", with_choice(5, encode_occupancy_grid(grid)));
  seeds.add("path",
            with_choice(6, encode_path(5.0, "map", {{1.0, Pose2()}, {2.0, Pose2(1, 0, 0)}})));
}

// Definitions the input carries: every primitive, bounded and fixed arrays, nested types, in
// both byte orders (encapsulation 00 01 little-endian, 00 00 big-endian).
void add_own_schemas(SeedWriter& seeds) {
  const std::string text =
      "int32 a\nstring<=8 b\nfloat64[] c\nuint8[2] d\nInner inner\n"
      "================================================================================\n"
      "MSG: test/Inner\nbool flag\nint16 small\n";
  CdrWriter little;
  little.put(std::int32_t{-7});
  little.string("hi");
  little.count(1);
  little.put(1.0);
  little.put(std::uint8_t{1});
  little.put(std::uint8_t{2});
  little.put(std::uint8_t{1});
  little.put(std::int16_t{-2});
  seeds.add("own_little_endian", own_schema("test/msg/Outer", text, little.bytes()));
  // The same values big-endian: header 00 00, then each field aligned from the header's end.
  const std::string big(
      "\x00\x00\x00\x00"
      "\xff\xff\xff\xf9"                  // a = -7
      "\x00\x00\x00\x03hi\x00\x00"        // b, padding to 4
      "\x00\x00\x00\x01"                  // c: 1 element, at 8 already
      "\x3f\xf0\x00\x00\x00\x00\x00\x00"  // 1.0
      "\x01\x02\x01\x00\xff\xfe",         // d, flag, padding, small = -2
      34);
  seeds.add("own_big_endian", own_schema("test/msg/Outer", text, big));
  // The rosbag2 test bag's test_msgs (BasicTypes, Arrays: every primitive and array kind).
  const auto bag = seeds.dataset("ros2/rosbag2/cdr_test_mcap/cdr_test_0.mcap");
  if (!bag) return;
  McapStorage storage(bag->string());
  std::size_t index = 0;
  while (const auto message = storage.next()) {
    const Ros2Topic& topic = storage.topics().at(message->topic);
    seeds.add("rosbag2_" + std::to_string(index++),
              own_schema(topic.type, topic.schema, message->data));
  }
}

void decode_own_schema(std::string_view input) {
  const auto parts = split_files(input, 3);
  if (parts.size() < 3) return;
  const MsgSchema schema(parts[0], parts[1]);
  (void)decode_cdr(schema, parts[2]);
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  add_standard_messages(seeds);
  add_own_schemas(seeds);
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  if (size == 0) return 0;
  const std::size_t choice = data[0] % (fuzz::kTypeCount + 1);
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (choice == fuzz::kOwnSchema) {
      fuzz::decode_own_schema(rest);
    } else {
      const MsgValue message = decode_cdr(fuzz::standard_schema(choice), rest);
      fuzz::to_measurement_structs(choice, message);
    }
  } catch (const CdrError& error) {
    // As Ros2BagReader reports them: an InputError naming the bag and topic, whose message
    // quotes the definition's own names (a type name may hold any byte: escaped there).
    fuzz::check_error_message(InputError("input.mcap", 0, "topic /fuzz", error.what()));
  } catch (const SchemaError& error) {
    fuzz::check_error_message(InputError("input.mcap", 0, "topic /fuzz", error.what()));
  }
  return 0;
}

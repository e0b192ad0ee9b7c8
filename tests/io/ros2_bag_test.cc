// ROS 2 bags written by `ros2 bag record` (rosbag2's own test bags, ../shared/datasets/ros2/
// rosbag2): the same 7 test_msgs messages in MCAP and in sqlite3 storage. Every message decodes
// by the definition its bag carries; both storages give the same values field by field; the
// fields whose values the definition itself states (the *_default arrays of test_msgs/Arrays)
// hold them; and the bag's figures are rosbag2's (SOURCES.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "laserslam/io/cdr_message.h"
#include "laserslam/io/ros2_bag_reader.h"
#include "laserslam/io/ros2_storage.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

struct DecodedMessage {
  std::string topic;
  std::uint64_t log_time_ns = 0;
  MsgValue value;
};

// The decoded values point into their schemas, which live as long as the test binary.
std::vector<DecodedMessage> decode_all(const std::filesystem::path& bag) {
  auto storage = open_ros2_storage(bag);
  static std::map<std::string, std::map<std::size_t, std::unique_ptr<MsgSchema>>> all_schemas;
  auto& schemas = all_schemas[bag.string()];
  std::vector<DecodedMessage> messages;
  while (const auto message = storage->next()) {
    const Ros2Topic& topic = storage->topics()[message->topic];
    auto& schema = schemas[message->topic];
    if (!schema) {
      EXPECT_EQ(topic.schema_encoding, "ros2msg") << topic.name;
      schema = std::make_unique<MsgSchema>(topic.type, topic.schema);
    }
    messages.push_back({topic.name, message->log_time_ns, decode_cdr(*schema, message->data)});
  }
  return messages;
}

// Field by field, recursively; numbers exactly (same bytes, same decoding).
void expect_same(const MsgValue& a, const MsgValue& b, const std::string& path) {
  ASSERT_EQ(a.kind(), b.kind()) << path;
  switch (a.kind()) {
    case MsgValue::Kind::kArray:
      ASSERT_EQ(a.size(), b.size()) << path;
      if (a.items().empty()) {
        EXPECT_EQ(a.doubles(), b.doubles()) << path;
      }
      for (std::size_t i = 0; i < a.items().size(); ++i)
        expect_same(a.items()[i], b.items()[i], path + "[" + std::to_string(i) + "]");
      break;
    case MsgValue::Kind::kStruct:
      ASSERT_EQ(a.definition()->fields.size(), b.definition()->fields.size()) << path;
      for (std::size_t i = 0; i < a.items().size(); ++i)
        expect_same(a.items()[i], b.items()[i], path + "." + a.definition()->fields[i].name);
      break;
    case MsgValue::Kind::kString:
      EXPECT_EQ(a.text(), b.text()) << path;
      break;
    default:
      EXPECT_EQ(a.unsigned_integer(), b.unsigned_integer()) << path;
      EXPECT_EQ(a.number(), b.number()) << path;
  }
}

TEST(Ros2Bag, BothStoragesDecodeToTheSameValues) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(mcap, "ros2/rosbag2/cdr_test_mcap");
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(sqlite, "ros2/rosbag2/cdr_test_sqlite3");
  const auto from_mcap = decode_all(mcap);
  const auto from_sqlite = decode_all(sqlite);
  ASSERT_EQ(from_mcap.size(), 7U);
  ASSERT_EQ(from_sqlite.size(), 7U);
  for (std::size_t i = 0; i < from_mcap.size(); ++i) {
    EXPECT_EQ(from_mcap[i].topic, from_sqlite[i].topic);
    EXPECT_EQ(from_mcap[i].log_time_ns, from_sqlite[i].log_time_ns);
    expect_same(from_mcap[i].value, from_sqlite[i].value, from_mcap[i].topic);
  }
}

TEST(Ros2Bag, ArraysHoldTheDefaultsTheirDefinitionStates) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(mcap, "ros2/rosbag2/cdr_test_mcap");
  std::size_t arrays = 0;
  for (const auto& message : decode_all(mcap)) {
    if (message.topic != "/array_topic") continue;
    ++arrays;
    const MsgValue& m = message.value;
    auto numbers = [&](const char* field) { return m[field].doubles(); };
    // test_msgs/msg/Arrays: "bool[3] bool_values_default [false, true, false]", ...
    EXPECT_EQ(numbers("bool_values_default"), (std::vector<double>{0, 1, 0}));
    EXPECT_EQ(numbers("byte_values_default"), (std::vector<double>{0, 1, 255}));
    EXPECT_EQ(numbers("char_values_default"), (std::vector<double>{0, 1, 127}));
    EXPECT_EQ(numbers("float32_values_default"), (std::vector<double>{1.125, 0.0, -1.125}));
    EXPECT_EQ(numbers("float64_values_default"), (std::vector<double>{3.1415, 0.0, -3.1415}));
    EXPECT_EQ(numbers("int8_values_default"), (std::vector<double>{0, 127, -128}));
    EXPECT_EQ(numbers("uint8_values_default"), (std::vector<double>{0, 1, 255}));
    EXPECT_EQ(numbers("int16_values_default"), (std::vector<double>{0, 32767, -32768}));
    EXPECT_EQ(numbers("uint16_values_default"), (std::vector<double>{0, 1, 65535}));
    EXPECT_EQ(numbers("int32_values_default"),
              (std::vector<double>{0, 2147483647.0, -2147483648.0}));
    EXPECT_EQ(numbers("uint32_values_default"), (std::vector<double>{0, 1, 4294967295.0}));
    const MsgValue& int64s = m["int64_values_default"];
    EXPECT_EQ(int64s.at(1).integer(), std::numeric_limits<std::int64_t>::max());
    EXPECT_EQ(int64s.at(2).integer(), std::numeric_limits<std::int64_t>::min());
    EXPECT_EQ(m["uint64_values_default"].at(2).unsigned_integer(),
              std::numeric_limits<std::uint64_t>::max());
    const MsgValue& strings = m["string_values_default"];
    ASSERT_EQ(strings.size(), 3U);
    EXPECT_EQ(strings.at(0).text(), "");
    EXPECT_EQ(strings.at(1).text(), "max value");
    EXPECT_EQ(strings.at(2).text(), "min value");
    // Nested messages in fixed arrays: three BasicTypes, three Constants (empty: one byte in
    // CDR), three Defaults holding the defaults of test_msgs/Defaults.
    ASSERT_EQ(m["basic_types_values"].size(), 3U);
    ASSERT_EQ(m["defaults_values"].size(), 3U);
    const MsgValue& defaults = m["defaults_values"].at(0);
    EXPECT_TRUE(defaults["bool_value"].boolean());
    EXPECT_EQ(defaults["byte_value"].integer(), 50);
    EXPECT_EQ(defaults["float32_value"].number(), 1.125);
    EXPECT_EQ(defaults["int16_value"].integer(), -1000);
    EXPECT_EQ(defaults["uint32_value"].integer(), 60000);
    EXPECT_EQ(defaults["int64_value"].integer(), -40000000);
    EXPECT_EQ(defaults["uint64_value"].integer(), 50000000);
  }
  EXPECT_EQ(arrays, 4U);
}

// rosbag2's own end-to-end test: 7 messages, start 1586406456.763032325, end
// 1586406456.914169506 (duration 0.151137181 s), /test_topic BasicTypes x 3, /array_topic
// Arrays x 4; from the folder (metadata.yaml) and from each storage file alone.
TEST(Ros2Bag, FiguresAreRosbag2s) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(mcap, "ros2/rosbag2/cdr_test_mcap");
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(sqlite, "ros2/rosbag2/cdr_test_sqlite3");
  for (const auto& bag : {mcap, sqlite, mcap / "cdr_test_0.mcap", sqlite / "cdr_test_0.db3"}) {
    const Ros2BagReader reader(bag);
    const auto range = reader.time_range_ns();
    ASSERT_TRUE(range) << bag;
    EXPECT_EQ(range->first, 1586406456763032325ULL) << bag;
    EXPECT_EQ(range->second - range->first, 151137181ULL) << bag;
    const auto topics = reader.topics();
    ASSERT_EQ(topics.size(), 2U) << bag;
    EXPECT_EQ(topics[0].topic, "/array_topic");
    EXPECT_EQ(topics[0].type, "test_msgs/msg/Arrays");
    EXPECT_EQ(topics[0].messages, 4U);
    EXPECT_EQ(topics[1].topic, "/test_topic");
    EXPECT_EQ(topics[1].type, "test_msgs/msg/BasicTypes");
    EXPECT_EQ(topics[1].messages, 3U);
  }
}

TEST(Ros2Bag, TalkerStringsDecode) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(mcap, "ros2/rosbag2/talker_mcap");
  std::size_t strings = 0;
  for (const auto& message : decode_all(mcap)) {
    if (message.topic != "/topic") continue;
    EXPECT_EQ(message.value["data"].text(), "Hello, world! " + std::to_string(strings));
    ++strings;
  }
  EXPECT_EQ(strings, 10U);
}

}  // namespace
}  // namespace laserslam

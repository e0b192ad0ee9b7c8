// Bad ROS 2 bags, beside the CARMEN table of bad_input_test.cc and with the same rules: one line
// naming the file and what is wrong, exit code 3, no output left behind. A bag cut off while
// recording is not an error: it is read up to its last whole record, with a warning.
#include <gtest/gtest.h>

#include <functional>

#include "laserslam/io/mcap_records.h"
#include "laserslam/io/ros2_definitions.h"
#include "laserslam/io/ros2_message_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

std::string scan_message(double stamp_s) {
  LaserScan scan;
  scan.timestamp_s = stamp_s;
  scan.angle_min_rad = -1.5;
  scan.angle_increment_rad = 0.01;
  scan.range_max_m = 30.0;
  scan.ranges_m.assign(301, 2.5F);
  return encode_laser_scan(scan, "laser");
}

// The pieces of a small MCAP file with LaserScans on /scan, to be broken one way or another.
struct McapParts {
  std::string schema_text = ros2_definition("sensor_msgs/msg/LaserScan");
  std::vector<std::string> topics = {"/scan"};
  std::string compression;  // of the chunk
  std::string message = scan_message(1.0);
  bool wrong_crc = false;
  std::int64_t chunk_length_change = 0;
  std::size_t cut_at = 0;  // > 0: the file ends after this many bytes
  bool chunked = true;     // false: the messages outside chunks, as a recorder streams them
};

std::string mcap_bytes(const McapParts& parts) {
  std::string out(mcap::kMagic);
  mcap::append_record(out, mcap::Header{"ros2", "test"});
  mcap::append_record(out,
                      mcap::Schema{1, "sensor_msgs/msg/LaserScan", "ros2msg", parts.schema_text});
  std::string records;
  for (std::size_t i = 0; i < parts.topics.size(); ++i) {
    const auto id = static_cast<std::uint16_t>(i + 1);
    mcap::append_record(out, mcap::Channel{id, 1, parts.topics[i], "cdr", {}});
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t t = 1000000000ULL * (1 + k);
      mcap::append_record(records, mcap::Message{id, static_cast<std::uint32_t>(k), t, t,
                                                 k == 0 ? parts.message : scan_message(1.0 + k)});
    }
  }
  if (!parts.chunked) {
    out += records;
    records.clear();
  }
  const std::uint32_t crc = mcap::crc32(records) ^ (parts.wrong_crc ? 1U : 0U);
  const std::size_t chunk_at = out.size();
  mcap::append_record(out, mcap::Chunk{1000000000ULL, 3000000000ULL, records.size(), crc,
                                       parts.compression, records});
  if (parts.chunk_length_change != 0) {
    std::uint64_t length = out.size() - chunk_at - mcap::kRecordPrefixBytes;
    length += static_cast<std::uint64_t>(parts.chunk_length_change);
    for (std::size_t i = 0; i < 8; ++i)
      out[chunk_at + 1 + i] = static_cast<char>(length >> (8 * i));
  }
  mcap::append_record(out, mcap::DataEnd{0});
  mcap::append_record(out, mcap::Footer{0, 0, 0});
  out.append(mcap::kMagic);
  if (parts.cut_at > 0) out.resize(parts.cut_at);
  return out;
}

struct Case {
  std::string name;
  std::function<std::string(const TemporaryDirectory&)> setup;  // returns the --log path
  std::string message;  // the end of the one line, after "laserslam: error: "
};

std::string write_mcap(const TemporaryDirectory& dir, const McapParts& parts) {
  write_text_file(dir / "in.mcap", mcap_bytes(parts));
  return (dir / "in.mcap").string();
}

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      {"bad_chunk_crc",
       [](const auto& d) {
         McapParts parts;
         parts.wrong_crc = true;
         return write_mcap(d, parts);
       },
       "in.mcap: Chunk at byte 603: CRC mismatch: the records' CRC-32 is 0x87b347ee, the chunk's "
       "uncompressed_crc 0x87b347ef"},
      {"chunk_overruns_file",
       [](const auto& d) {
         McapParts parts;
         parts.chunk_length_change = 100000;
         return write_mcap(d, parts);
       },
       "in.mcap: Chunk at byte 603: its declared length of 103925 bytes runs past the end of the "
       "file (3975 bytes left)"},
      {"unknown_compression",
       [](const auto& d) {
         McapParts parts;
         parts.compression = "brotli";
         return write_mcap(d, parts);
       },
       "in.mcap: Chunk at byte 603: unknown compression 'brotli' (expected \"\" (none), lz4 or "
       "zstd)"},
      {"schema_does_not_parse",
       [](const auto& d) {
         McapParts parts;
         parts.schema_text = "std_msgs/Header header\nfloat32[ ranges\n";
         return write_mcap(d, parts);
       },
       "in.mcap: topic /scan: its schema does not parse: sensor_msgs/LaserScan (schema line 2): "
       "array type float32[ has no closing ']'"},
      {"cdr_shorter_than_schema",
       [](const auto& d) {
         McapParts parts;
         parts.message = parts.message.substr(0, 40);
         return write_mcap(d, parts);
       },
       "in.mcap: topic /scan message 1 (log time 1000000000 ns): sensor_msgs/LaserScan field "
       "scan_time: the message ends here (needs 4 bytes at byte 40 of 40)"},
      {"two_scan_topics",
       [](const auto& d) {
         McapParts parts;
         parts.topics = {"/front/scan", "/rear/scan"};
         return write_mcap(d, parts);
       },
       "in.mcap: scan_topic: the bag has 2 sensor_msgs/LaserScan topics (/front/scan, "
       "/rear/scan); choose one with --scan-topic"},
      {"db3_not_sqlite",
       [](const auto& d) {
         write_text_file(d / "in.db3", "this is not a database\n");
         return (d / "in.db3").string();
       },
       "in.db3: not an SQLite database (no 'SQLite format 3' header)"},
      {"metadata_names_missing_file",
       [](const auto& d) {
         std::filesystem::create_directories(d / "bag");
         write_text_file(d / "bag" / "metadata.yaml",
                         "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n"
                         "  relative_file_paths:\n    - bag_0.mcap\n");
         return (d / "bag").string();
       },
       "bag/metadata.yaml: relative_file_paths: names bag_0.mcap, which is not in {dir}/bag"},
      {"binary_file_not_a_log",
       [](const auto& d) {
         write_text_file(d / "in.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
         return (d / "in.png").string();
       },
       "in.png: not a laser log (binary, and not any of: CARMEN (plain or .gz), ROS 1 bag, ROS 2 "
       "bag (MCAP, .db3, or a rosbag2 folder))"},
  };
  return table;
}

std::string with_dir(std::string text, const TemporaryDirectory& dir) {
  const auto at = text.find("{dir}");
  if (at != std::string::npos) text.replace(at, 5, dir.path().string());
  return text;
}

class Ros2BadInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Ros2BadInput, OneClearLineNonZeroExitNoOutput) {
  const Case& c = cases()[GetParam()];
  TemporaryDirectory dir;
  const std::string log = c.setup(dir);
  const auto before = testing::list_files(dir.path());
  const auto result = run_cli({"map", "--log", log, "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(result.exit_code, 3) << c.name << ": " << result.error;
  EXPECT_EQ(result.error,
            "laserslam: error: " + dir.path().string() + "/" + with_dir(c.message, dir) + "\n")
      << c.name;
  EXPECT_EQ(testing::list_files(dir.path()), before) << c.name << ": nothing written";
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Table, Ros2BadInput, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const auto& param_info) { return cases()[param_info.param].name; });

// A recording cut off mid-record (no footer): read up to the cut, with a warning.
TEST(Ros2BadInput, TruncatedMcapIsReadUpToTheCutWithAWarning) {
  TemporaryDirectory dir;
  McapParts parts;
  parts.chunked = false;
  const std::string whole = mcap_bytes(parts);
  // Inside the third message: two whole scans before the cut.
  write_text_file(dir / "cut.mcap", whole.substr(0, whole.size() - 700));
  const auto map = run_cli({"info", "--log", (dir / "cut.mcap").string(), "--json"});
  EXPECT_EQ(map.exit_code, 0) << map.error;
  EXPECT_TRUE(map.error.starts_with("laserslam: warning: " + (dir / "cut.mcap").string() +
                                    ": the file ends inside a Message record at byte "))
      << map.error;
  EXPECT_TRUE(
      map.error.ends_with("(cut off while being written?): read up to its last whole "
                          "record\n"))
      << map.error;
  EXPECT_NE(map.output.find("\"laser_messages\": 2"), std::string::npos) << map.output;
}

}  // namespace
}  // namespace laserslam

// The MCAP format's own conformance suite (foxglove/mcap tests/conformance/data, 416 files in
// ../shared/datasets/ros2/mcap-conformance): each .mcap beside a .json of the records a streamed
// reader must return (Chunk records replaced by their contents, Message Index records left out;
// fields sorted by name, numbers as strings, bytes as lists, maps as objects). Every record and
// every field read here must equal the .json's. Files with chunk indexes are also read through
// the index, and must give the same messages, schemas, channels and statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/mcap_conformance_rebuild.h"
#include "laserslam/io/mcap_file.h"
#include "laserslam/io/mcap_stream.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using nlohmann::json;

json bytes_json(std::string_view bytes) {
  json list = json::array();
  for (const char byte : bytes) list.push_back(std::to_string(static_cast<unsigned char>(byte)));
  return list;
}

template <typename Map>
json map_json(const Map& map) {
  json object = json::object();
  for (const auto& [key, value] : map) {
    if constexpr (std::is_same_v<typename Map::mapped_type, std::string>) {
      object[std::string(key)] = value;
    } else {
      object[std::to_string(key)] = std::to_string(value);
    }
  }
  return object;
}

// {"type": T, "fields": [[name, value], ...]} with the names in alphabetical order.
class RecordJson {
 public:
  explicit RecordJson(std::string type) : type_(std::move(type)) {}
  RecordJson& number(const std::string& name, std::uint64_t value) {
    fields_[name] = std::to_string(value);
    return *this;
  }
  RecordJson& text(const std::string& name, const std::string& value) {
    fields_[name] = value;
    return *this;
  }
  RecordJson& value(const std::string& name, json value) {
    fields_[name] = std::move(value);
    return *this;
  }
  json done() const {
    json fields = json::array();
    for (const auto& [name, value] : fields_) fields.push_back(json::array({name, value}));
    return {{"type", type_}, {"fields", fields}};
  }

 private:
  std::string type_;
  std::map<std::string, json> fields_;
};

json record_json(const mcap::Header& r) {
  return RecordJson("Header").text("profile", r.profile).text("library", r.library).done();
}
json record_json(const mcap::Footer& r) {
  return RecordJson("Footer")
      .number("summary_start", r.summary_start)
      .number("summary_offset_start", r.summary_offset_start)
      .number("summary_crc", r.summary_crc)
      .done();
}
json record_json(const mcap::Schema& r) {
  return RecordJson("Schema")
      .number("id", r.id)
      .text("name", r.name)
      .text("encoding", r.encoding)
      .value("data", bytes_json(r.data))
      .done();
}
json record_json(const mcap::Channel& r) {
  return RecordJson("Channel")
      .number("id", r.id)
      .number("schema_id", r.schema_id)
      .text("topic", r.topic)
      .text("message_encoding", r.message_encoding)
      .value("metadata", map_json(r.metadata))
      .done();
}
json record_json(const mcap::Message& r) {
  return RecordJson("Message")
      .number("channel_id", r.channel_id)
      .number("sequence", r.sequence)
      .number("log_time", r.log_time)
      .number("publish_time", r.publish_time)
      .value("data", bytes_json(r.data))
      .done();
}
json record_json(const mcap::ChunkIndex& r) {
  return RecordJson("ChunkIndex")
      .number("message_start_time", r.message_start_time)
      .number("message_end_time", r.message_end_time)
      .number("chunk_start_offset", r.chunk_start_offset)
      .number("chunk_length", r.chunk_length)
      .value("message_index_offsets", map_json(r.message_index_offsets))
      .number("message_index_length", r.message_index_length)
      .text("compression", r.compression)
      .number("compressed_size", r.compressed_size)
      .number("uncompressed_size", r.uncompressed_size)
      .done();
}
json record_json(const mcap::Attachment& r) {
  // The reference reader checks and then drops the attachment's crc.
  return RecordJson("Attachment")
      .number("log_time", r.log_time)
      .number("create_time", r.create_time)
      .text("name", r.name)
      .text("media_type", r.media_type)
      .value("data", bytes_json(r.data))
      .done();
}
json record_json(const mcap::AttachmentIndex& r) {
  return RecordJson("AttachmentIndex")
      .number("offset", r.offset)
      .number("length", r.length)
      .number("log_time", r.log_time)
      .number("create_time", r.create_time)
      .number("data_size", r.data_size)
      .text("name", r.name)
      .text("media_type", r.media_type)
      .done();
}
json record_json(const mcap::Statistics& r) {
  return RecordJson("Statistics")
      .number("message_count", r.message_count)
      .number("schema_count", r.schema_count)
      .number("channel_count", r.channel_count)
      .number("attachment_count", r.attachment_count)
      .number("metadata_count", r.metadata_count)
      .number("chunk_count", r.chunk_count)
      .number("message_start_time", r.message_start_time)
      .number("message_end_time", r.message_end_time)
      .value("channel_message_counts", map_json(r.channel_message_counts))
      .done();
}
json record_json(const mcap::Metadata& r) {
  return RecordJson("Metadata").text("name", r.name).value("metadata", map_json(r.metadata)).done();
}
json record_json(const mcap::MetadataIndex& r) {
  return RecordJson("MetadataIndex")
      .number("offset", r.offset)
      .number("length", r.length)
      .text("name", r.name)
      .done();
}
json record_json(const mcap::SummaryOffset& r) {
  return RecordJson("SummaryOffset")
      .number("group_opcode", r.group_opcode)
      .number("group_start", r.group_start)
      .number("group_length", r.group_length)
      .done();
}
json record_json(const mcap::DataEnd& r) {
  return RecordJson("DataEnd").number("data_section_crc", r.data_section_crc).done();
}
// Never in a streamed reader's output (chunks are expanded, message indexes left out).
json record_json(const mcap::Chunk& /*r*/) { return RecordJson("Chunk").done(); }
json record_json(const mcap::MessageIndex& /*r*/) { return RecordJson("MessageIndex").done(); }
json record_json(const mcap::UnknownRecord& r) {
  return RecordJson("Unknown").number("opcode", r.opcode).done();
}

struct ConformanceFile {
  std::filesystem::path path;
  json expected;
  std::string bytes;  // the file's, or rebuilt from the .json when the file is an LFS pointer
  std::optional<testing::LfsPointer> pointer;
};

const std::vector<ConformanceFile>& conformance_files(const std::filesystem::path& suite) {
  static std::vector<ConformanceFile> files;
  if (!files.empty()) return files;
  for (const auto& path : testing::list_files(suite)) {
    if (path.extension() != ".mcap") continue;
    ConformanceFile file;
    file.path = path;
    std::ifstream in(std::filesystem::path(path).replace_extension(".json"));
    file.expected = json::parse(in);
    file.pointer = testing::read_lfs_pointer(path);
    file.bytes = file.pointer ? testing::rebuild_conformance_file(file.expected)
                              : testing::read_text_file(path);
    files.push_back(std::move(file));
  }
  return files;
}

json read_streamed(const ConformanceFile& file) {
  mcap::RecordStream stream(file.path.string(), file.bytes);
  json records = json::array();
  while (const auto record = stream.next()) {
    if (std::holds_alternative<mcap::MessageIndex>(*record)) continue;
    records.push_back(std::visit([](const auto& r) { return record_json(r); }, *record));
  }
  EXPECT_TRUE(stream.warnings().empty()) << file.path;
  return records;
}

// The same records through the index: schemas, channels, messages in log-time order, statistics.
json read_indexed(const ConformanceFile& file) {
  mcap::McapFile mcap(file.path.string(), file.bytes);
  EXPECT_TRUE(mcap.indexed()) << file.path;
  json result = {{"schemas", json::array()},
                 {"channels", json::array()},
                 {"messages", json::array()},
                 {"statistics", json::array()}};
  for (const auto& [id, schema] : mcap.schemas()) result["schemas"].push_back(record_json(schema));
  for (const auto& [id, channel] : mcap.channels())
    result["channels"].push_back(record_json(channel));
  mcap::MessageReader reader(mcap);
  while (const auto message = reader.next()) result["messages"].push_back(record_json(*message));
  if (mcap.statistics()) result["statistics"].push_back(record_json(*mcap.statistics()));
  return result;
}

// As the reference runner expects it (IndexedReadTestRunner.expectedResult): schemas and channels
// once per id, by id; messages stably sorted by log_time.
json expected_indexed(const json& records) {
  std::map<std::uint64_t, json> schemas;
  std::map<std::uint64_t, json> channels;
  std::vector<std::pair<std::uint64_t, json>> messages;
  json statistics = json::array();
  auto field = [](const json& record, const std::string& name) {
    for (const auto& f : record["fields"]) {
      if (f[0] == name) return std::stoull(f[1].get<std::string>());
    }
    return 0ULL;
  };
  for (const auto& record : records) {
    const std::string type = record["type"];
    if (type == "Schema") schemas.try_emplace(field(record, "id"), record);
    if (type == "Channel") channels.try_emplace(field(record, "id"), record);
    if (type == "Message") messages.emplace_back(field(record, "log_time"), record);
    if (type == "Statistics") statistics.push_back(record);
  }
  std::stable_sort(messages.begin(), messages.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  json result = {{"schemas", json::array()},
                 {"channels", json::array()},
                 {"messages", json::array()},
                 {"statistics", statistics}};
  for (const auto& [id, schema] : schemas) result["schemas"].push_back(schema);
  for (const auto& [id, channel] : channels) result["channels"].push_back(channel);
  for (const auto& [time, message] : messages) result["messages"].push_back(message);
  return result;
}

bool has_features(const std::string& name, std::initializer_list<const char*> features) {
  for (const char* feature : features) {
    if (name.find(std::string("-") + feature) == std::string::npos) return false;
  }
  return true;
}

// A file of the suite that is an LFS pointer is read as rebuilt only when the rebuilt bytes are
// the original's (same SHA-256 and size as the pointer records).
TEST(McapConformance, RebuiltFilesAreTheOriginals) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(suite, "ros2/mcap-conformance");
  const auto& files = conformance_files(suite);
  testing::TemporaryDirectory dir;
  std::vector<std::filesystem::path> rebuilt;
  std::vector<std::string> expected_sums;
  for (const auto& file : files) {
    if (!file.pointer) continue;
    EXPECT_EQ(file.bytes.size(), file.pointer->size) << file.path;
    rebuilt.push_back(dir / file.path.filename().string());
    testing::write_text_file(rebuilt.back(), file.bytes);
    expected_sums.push_back(file.pointer->sha256);
  }
  const auto sums = testing::sha256_of_files(rebuilt);
  ASSERT_EQ(sums.size(), rebuilt.size());
  std::size_t matching = 0;
  for (std::size_t i = 0; i < sums.size(); ++i) {
    EXPECT_EQ(sums[i], expected_sums[i]) << rebuilt[i].filename();
    matching += sums[i] == expected_sums[i] ? 1 : 0;
  }
  EXPECT_EQ(matching, rebuilt.size());
}

TEST(McapConformance, EveryFileReadsAsItsJsonSays) {
  LASERSLAM_REQUIRE_DATASET_DIRECTORY(suite, "ros2/mcap-conformance");
  const auto& files = conformance_files(suite);
  std::size_t indexed = 0;
  std::vector<std::string> failed;
  for (const auto& file : files) {
    const std::string name = file.path.filename().string();
    try {
      const json records = read_streamed(file);
      if (records != file.expected["records"]) {
        failed.push_back(name + " (streamed)");
        ADD_FAILURE() << file.path << "\nread:     " << records.dump()
                      << "\nexpected: " << file.expected["records"].dump();
      }
      // As the reference indexed readers: chunked files whose summary has the chunk indexes and
      // repeats the schemas and channels.
      if (has_features(name, {"ch", "chx", "rch", "rsh"})) {
        ++indexed;
        const json through_index = read_indexed(file);
        if (through_index != expected_indexed(file.expected["records"])) {
          failed.push_back(name + " (indexed)");
          ADD_FAILURE() << file.path << "\nindexed:  " << through_index.dump()
                        << "\nexpected: " << expected_indexed(file.expected["records"]).dump();
        }
      }
    } catch (const std::exception& error) {
      failed.push_back(name + ": " + error.what());
      ADD_FAILURE() << error.what();
    }
  }
  EXPECT_EQ(files.size(), 416U);
  EXPECT_EQ(indexed, 32U);  // 16 OneMessage and 16 TenMessages variants
  EXPECT_TRUE(failed.empty()) << failed.size() << " of " << files.size() << " failed";
}

}  // namespace
}  // namespace laserslam

#include "laserslam/io/bag_file.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <system_error>

#include "laserslam/common/error.h"
#include "laserslam/io/bag_compression.h"

namespace laserslam {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
constexpr std::uint64_t kMaxHeaderBytes = 1U << 20U;
constexpr std::uint64_t kMaxChunkBytes = 1U << 30U;  // roslz4/rosbag default chunks are 768 KiB

enum Op : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

std::uint32_t load_u32(const char* bytes) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8U) | static_cast<unsigned char>(bytes[i]);
  return value;
}

std::uint64_t load_u64(const char* bytes) {
  return static_cast<std::uint64_t>(load_u32(bytes)) |
         (static_cast<std::uint64_t>(load_u32(bytes + 4)) << 32U);
}

// ROS time: uint32 seconds, uint32 nanoseconds.
std::uint64_t load_time_ns(const char* bytes) {
  return static_cast<std::uint64_t>(load_u32(bytes)) * 1000000000ULL + load_u32(bytes + 4);
}

using Fields = std::map<std::string, std::string, std::less<>>;

// A record header: a sequence of (uint32 length, "name=value") fields. Returns an error text, or
// an empty string when the header is well formed.
std::string parse_fields(std::string_view bytes, Fields& fields) {
  std::size_t at = 0;
  while (at < bytes.size()) {
    if (bytes.size() - at < 4) return "header field length cut short";
    const std::uint32_t length = load_u32(bytes.data() + at);
    at += 4;
    if (length > bytes.size() - at) {
      return "header field of " + std::to_string(length) + " bytes runs past the header's end";
    }
    const std::string_view field = bytes.substr(at, length);
    at += length;
    const auto equals = field.find('=');
    if (equals == std::string_view::npos) return "header field without '='";
    fields.emplace(std::string(field.substr(0, equals)), std::string(field.substr(equals + 1)));
  }
  return {};
}

const char* op_name(std::uint8_t op) {
  switch (op) {
    case kMessageData:
      return "message record";
    case kBagHeader:
      return "bag header";
    case kIndexData:
      return "index record";
    case kChunk:
      return "chunk";
    case kChunkInfo:
      return "chunk info";
    case kConnection:
      return "connection record";
    default:
      return "record";
  }
}

}  // namespace

struct BagFile::Record {
  std::uint64_t position = 0;
  std::uint8_t op = 0;
  Fields fields;
  std::uint64_t data_position = 0;
  std::uint32_t data_size = 0;
  std::string data;  // only when read with_data
  std::uint64_t end = 0;

  const std::string* field(std::string_view name) const {
    const auto it = fields.find(name);
    return it == fields.end() ? nullptr : &it->second;
  }
};

bool is_ros_bag(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[9] = {};
  in.read(head, sizeof(head));
  return in.gcount() == sizeof(head) && std::string_view(head, sizeof(head)) == "#ROSBAG V";
}

void BagFile::fail(std::uint64_t position, const std::string& what,
                   const std::string& message) const {
  throw InputError(path_, 0, what + " at byte " + std::to_string(position), message);
}

BagFile::BagFile(std::string path) : path_(std::move(path)) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path_, error))
    throw InputError(path_, 0, "", "no such file");
  size_bytes_ = std::filesystem::file_size(path_, error);
  file_.open(path_, std::ios::binary);
  if (!file_) throw InputError(path_, 0, "", "cannot open for reading");
  std::string magic(kMagic.size(), '\0');
  file_.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (magic != kMagic) {
    if (magic.starts_with("#ROSBAG V")) {
      const std::string version = magic.substr(9, magic.find('\n') - 9);
      throw InputError(path_, 0, "", "ROS bag version " + version + " is not supported (only 2.0)");
    }
    throw InputError(path_, 0, "", "not a ROS bag (no '#ROSBAG V2.0' line at the start)");
  }
  const Record header = read_record(kMagic.size(), false);
  if (header.op != kBagHeader) fail(header.position, "record", "expected the bag header record");
  const std::string* index_pos = header.field("index_pos");
  const std::string* conn_count = header.field("conn_count");
  const std::string* chunk_count = header.field("chunk_count");
  if (index_pos == nullptr || index_pos->size() != 8 || conn_count == nullptr ||
      conn_count->size() != 4 || chunk_count == nullptr || chunk_count->size() != 4) {
    fail(header.position, "bag header", "index_pos, conn_count or chunk_count missing");
  }
  const std::uint64_t index_position = load_u64(index_pos->data());
  if (index_position == 0) {
    fail(header.position, "bag header",
         "the bag has no index (its recording was interrupted?); run 'rosbag reindex' on it");
  }
  if (index_position < header.end || index_position >= size_bytes_) {
    fail(header.position, "bag header",
         "index position " + std::to_string(index_position) + " is outside the file (" +
             std::to_string(size_bytes_) + " bytes): truncated?");
  }
  read_index(index_position);
  if (connections_.size() != load_u32(conn_count->data()) ||
      chunks_.size() != load_u32(chunk_count->data())) {
    fail(index_position, "index",
         "holds " + std::to_string(connections_.size()) + " connections and " +
             std::to_string(chunks_.size()) + " chunk infos, the bag header announces " +
             std::to_string(load_u32(conn_count->data())) + " and " +
             std::to_string(load_u32(chunk_count->data())) + ": truncated?");
  }
}

BagFile::Record BagFile::read_record(std::uint64_t position, bool with_data) {
  Record record;
  record.position = position;
  auto read_at = [&](std::uint64_t at, char* out, std::uint64_t count, const char* what) {
    if (at + count > size_bytes_) {
      fail(position, "record",
           std::string("truncated: its ") + what + " needs bytes up to " +
               std::to_string(at + count) + ", the file ends at " + std::to_string(size_bytes_));
    }
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(at));
    file_.read(out, static_cast<std::streamsize>(count));
    if (static_cast<std::uint64_t>(file_.gcount()) != count) fail(position, "record", "read error");
  };
  char length[4];
  read_at(position, length, 4, "header length");
  const std::uint32_t header_size = load_u32(length);
  if (header_size > kMaxHeaderBytes) {
    fail(position, "record",
         "header length " + std::to_string(header_size) + " is absurd: corrupt?");
  }
  std::string header(header_size, '\0');
  read_at(position + 4, header.data(), header_size, "header");
  if (const std::string problem = parse_fields(header, record.fields); !problem.empty()) {
    fail(position, "record", problem);
  }
  const std::string* op = record.field("op");
  if (op == nullptr || op->size() != 1) fail(position, "record", "header has no op field");
  record.op = static_cast<std::uint8_t>((*op)[0]);
  read_at(position + 4 + header_size, length, 4, "data length");
  record.data_size = load_u32(length);
  record.data_position = position + 8 + header_size;
  record.end = record.data_position + record.data_size;
  if (record.end > size_bytes_) {
    fail(position, op_name(record.op),
         "truncated: its data needs bytes up to " + std::to_string(record.end) +
             ", the file ends at " + std::to_string(size_bytes_));
  }
  if (with_data) {
    record.data.resize(record.data_size);
    read_at(record.data_position, record.data.data(), record.data_size, "data");
  }
  return record;
}

void BagFile::read_index(std::uint64_t index_position) {
  for (std::uint64_t at = index_position; at < size_bytes_;) {
    Record record = read_record(at, true);
    auto require = [&](std::string_view name, std::size_t size) -> const char* {
      const std::string* value = record.field(name);
      if (value == nullptr || value->size() != size) {
        fail(at, op_name(record.op), "header field " + std::string(name) + " missing or malformed");
      }
      return value->data();
    };
    if (record.op == kConnection) {
      BagConnection connection;
      connection.id = load_u32(require("conn", 4));
      const std::string* topic = record.field("topic");
      if (topic == nullptr) fail(at, "connection record", "header field topic missing");
      connection.topic = *topic;
      Fields details;
      if (const std::string problem = parse_fields(record.data, details); !problem.empty()) {
        fail(at, "connection record", problem);
      }
      connection.type = details["type"];
      connection.md5sum = details["md5sum"];
      connection.callerid = details["callerid"];
      connection.latching = details["latching"] == "1";
      connections_.push_back(std::move(connection));
    } else if (record.op == kChunkInfo) {
      BagChunkInfo info;
      if (load_u32(require("ver", 4)) != 1) fail(at, "chunk info", "version is not 1");
      info.position = load_u64(require("chunk_pos", 8));
      info.start_time_ns = load_time_ns(require("start_time", 8));
      info.end_time_ns = load_time_ns(require("end_time", 8));
      const std::uint32_t count = load_u32(require("count", 4));
      if (record.data.size() != 8ULL * count)
        fail(at, "chunk info", "data size does not match count");
      for (std::uint32_t i = 0; i < count; ++i) {
        const std::size_t offset = 8 * static_cast<std::size_t>(i);
        info.message_counts[load_u32(record.data.data() + offset)] =
            load_u32(record.data.data() + offset + 4);
      }
      if (info.position >= index_position)
        fail(at, "chunk info", "chunk position beyond the chunks");
      chunks_.push_back(std::move(info));
    }
    at = record.end;
  }
  std::sort(chunks_.begin(), chunks_.end(),
            [](const BagChunkInfo& a, const BagChunkInfo& b) { return a.position < b.position; });
}

const BagConnection* BagFile::connection(std::uint32_t id) const {
  for (const auto& connection : connections_) {
    if (connection.id == id) return &connection;
  }
  return nullptr;
}

void BagFile::decompress_chunk_into(const BagChunkInfo& info, std::vector<char>& buffer) {
  const Record chunk = read_record(info.position, true);
  if (chunk.op != kChunk) fail(info.position, "record", "the index points at a non-chunk record");
  const std::string* compression = chunk.field("compression");
  const std::string* size = chunk.field("size");
  if (compression == nullptr || size == nullptr || size->size() != 4) {
    fail(info.position, "chunk", "header field compression or size missing");
  }
  const std::uint32_t uncompressed_size = load_u32(size->data());
  if (uncompressed_size > kMaxChunkBytes) {
    fail(info.position, "chunk",
         "declared size " + std::to_string(uncompressed_size) + " is absurd");
  }
  if (const std::string problem = decompress_chunk(ChunkContainer::kRosBag, *compression,
                                                   chunk.data, uncompressed_size, buffer);
      !problem.empty()) {
    fail(info.position, "chunk", problem);
  }
}

std::vector<BagMessageRecord> BagFile::read_chunk(const BagChunkInfo& info,
                                                  std::vector<char>& buffer) {
  decompress_chunk_into(info, buffer);
  std::vector<BagMessageRecord> messages;
  const std::string_view bytes(buffer.data(), buffer.size());
  for (std::size_t at = 0; at < bytes.size();) {
    auto inner_fail = [&](const std::string& message) {
      fail(info.position, "chunk", "record at offset " + std::to_string(at) + ": " + message);
    };
    if (bytes.size() - at < 4) inner_fail("cut short");
    const std::uint32_t header_size = load_u32(bytes.data() + at);
    if (header_size > bytes.size() - at - 4) inner_fail("header runs past the chunk's end");
    Fields fields;
    if (const std::string problem = parse_fields(bytes.substr(at + 4, header_size), fields);
        !problem.empty()) {
      inner_fail(problem);
    }
    const std::size_t data_at = at + 4 + header_size;
    if (bytes.size() - data_at < 4) inner_fail("data length cut short");
    const std::uint32_t data_size = load_u32(bytes.data() + data_at);
    if (data_size > bytes.size() - data_at - 4) inner_fail("data runs past the chunk's end");
    const std::string_view data = bytes.substr(data_at + 4, data_size);
    const auto op = fields.find("op");
    if (op == fields.end() || op->second.size() != 1) inner_fail("header has no op field");
    const auto field = [&](std::string_view name, std::size_t length) {
      const auto it = fields.find(name);
      if (it == fields.end() || it->second.size() != length) {
        inner_fail("header field " + std::string(name) + " missing or malformed");
      }
      return it->second.data();
    };
    if (op->second[0] == static_cast<char>(kMessageData)) {
      messages.push_back({load_u32(field("conn", 4)), load_time_ns(field("time", 8)), at, data});
    } else if (op->second[0] == static_cast<char>(kConnection)) {
      // Connections are repeated in the index; one seen only here is taken too.
      const std::uint32_t id = load_u32(field("conn", 4));
      if (connection(id) == nullptr) {
        Fields details;
        if (const std::string problem = parse_fields(data, details); !problem.empty()) {
          inner_fail(problem);
        }
        connections_.push_back({id, fields["topic"], details["type"], details["md5sum"],
                                details["callerid"], details["latching"] == "1"});
      }
    } else {
      inner_fail(std::string("unexpected ") + op_name(static_cast<std::uint8_t>(op->second[0])) +
                 " inside a chunk");
    }
    at = data_at + 4 + data_size;
  }
  return messages;
}

}  // namespace laserslam

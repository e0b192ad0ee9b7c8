#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace laserslam::mcap {

// The records of the MCAP container format, major version 0 (https://mcap.dev/spec, "Records"),
// with the spec's field names. Byte fields that can be large (message and attachment data, chunk
// contents) are views into the buffer the record was parsed from: the caller keeps it alive.

inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};
// opcode (1) + content length (8)
inline constexpr std::size_t kRecordPrefixBytes = 9;
// The footer's content: summary_start, summary_offset_start (uint64), summary_crc (uint32).
inline constexpr std::size_t kFooterContentBytes = 20;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

struct Schema {
  std::uint16_t id = 0;  // 0 is invalid: readers ignore such a schema
  std::string name;
  std::string encoding;  // e.g. "ros2msg"
  std::string data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  // 0: no schema
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // ns
  std::uint64_t publish_time = 0;  // ns
  std::string_view data;
};

struct Chunk {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  // 0: not computed
  std::string compression;             // "", "lz4" or "zstd"
  std::string_view records;            // compressed
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  // (log_time, offset in chunk)
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;  // of the whole record, opcode and length included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Attachment {
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::string name;
  std::string media_type;
  std::string_view data;
  std::uint32_t crc = 0;  // of the fields before it; 0: not computed
};

struct AttachmentIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct DataEnd {
  std::uint32_t data_section_crc = 0;  // 0: not computed
};

// An opcode this reader does not know (0x10-0x7F are reserved for later versions, 0x80-0xFF for
// extensions): skipped, as the spec asks.
struct UnknownRecord {
  std::uint8_t opcode = 0;
  std::string_view content;
};

using Record = std::variant<Header, Footer, Schema, Channel, Message, Chunk, MessageIndex,
                            ChunkIndex, Attachment, AttachmentIndex, Statistics, Metadata,
                            MetadataIndex, SummaryOffset, DataEnd, UnknownRecord>;

// A record whose content does not hold its fields (a string longer than the record, ...).
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses one record's content (the bytes after opcode and length). Fields added after the
// spec's (a later minor version's, or padding) are ignored. Throws RecordError.
Record parse_record(std::uint8_t opcode, std::string_view content);

// The framing of the record at byte `at` of `bytes` (a file, a chunk's records, a summary).
struct RecordSpan {
  std::uint8_t opcode = 0;
  std::string_view content;
  std::size_t end = 0;  // where the next record starts
};
// Throws RecordError when its opcode and length, or its content, run past the end of `bytes`.
RecordSpan record_at(std::string_view bytes, std::size_t at);

// The spec's name of a record type ("Chunk", "MessageIndex", ...), for messages.
std::string_view record_name(std::uint8_t opcode);
std::string_view record_name(const Record& record);

// CRC-32 (ISO-HDLC, as zlib computes it) of `bytes`, continuing from `crc`: the checksum of
// chunks, attachments, the data section and the summary.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

// Appends opcode, length and content of `record` to `out` (UnknownRecord: its content as is).
void append_record(std::string& out, const Record& record);

}  // namespace laserslam::mcap

// MCAP record contents, field by field (https://mcap.dev/spec, "Records" and "Serialization":
// little-endian integers; String = uint32 length + bytes; Map and Array = uint32 byte length +
// entries; Chunk records and Attachment data = uint64 length + bytes).
#include <zlib.h>

#include <cstring>

#include "laserslam/io/mcap_records.h"

namespace laserslam::mcap {
namespace {

class FieldReader {
 public:
  FieldReader(std::string_view bytes, std::string_view record) : bytes_(bytes), record_(record) {}

  template <typename T>
  T integer(const char* field) {
    need(sizeof(T), field);
    T value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      value |=
          static_cast<T>(static_cast<T>(static_cast<unsigned char>(bytes_[at_ + i])) << (8U * i));
    }
    at_ += sizeof(T);
    return value;
  }
  std::string_view bytes(std::uint64_t length, const char* field) {
    need(length, field);
    const std::string_view value = bytes_.substr(at_, length);
    at_ += length;
    return value;
  }
  std::string string(const char* field) {
    const auto length = integer<std::uint32_t>(field);
    return std::string(bytes(length, field));
  }
  std::string_view rest() {
    const std::string_view value = bytes_.substr(at_);
    at_ = bytes_.size();
    return value;
  }
  // The entries of a Map or Array field: a reader over its byte length's bytes.
  FieldReader group(const char* field) {
    const auto length = integer<std::uint32_t>(field);
    return {bytes(length, field), record_};
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t count, const char* field) const {
    if (count > bytes_.size() - at_) {
      throw RecordError(std::string(record_) + " field " + field + " needs " +
                        std::to_string(count) + " bytes at byte " + std::to_string(at_) +
                        " of the record, which holds " + std::to_string(bytes_.size()));
    }
  }

  std::string_view bytes_;
  std::string_view record_;
  std::size_t at_ = 0;
};

std::map<std::string, std::string> string_map(FieldReader& in, const char* field) {
  FieldReader entries = in.group(field);
  std::map<std::string, std::string> map;
  while (!entries.done()) {
    std::string key = entries.string(field);
    map[std::move(key)] = entries.string(field);
  }
  return map;
}

std::map<std::uint16_t, std::uint64_t> id_map(FieldReader& in, const char* field) {
  FieldReader entries = in.group(field);
  std::map<std::uint16_t, std::uint64_t> map;
  while (!entries.done()) {
    const auto key = entries.integer<std::uint16_t>(field);
    map[key] = entries.integer<std::uint64_t>(field);
  }
  return map;
}

Record parse_schema(FieldReader& in) {
  Schema s;
  s.id = in.integer<std::uint16_t>("id");
  s.name = in.string("name");
  s.encoding = in.string("encoding");
  s.data = in.string("data");
  return s;
}

Record parse_channel(FieldReader& in) {
  Channel c;
  c.id = in.integer<std::uint16_t>("id");
  c.schema_id = in.integer<std::uint16_t>("schema_id");
  c.topic = in.string("topic");
  c.message_encoding = in.string("message_encoding");
  c.metadata = string_map(in, "metadata");
  return c;
}

Record parse_message(FieldReader& in) {
  Message m;
  m.channel_id = in.integer<std::uint16_t>("channel_id");
  m.sequence = in.integer<std::uint32_t>("sequence");
  m.log_time = in.integer<std::uint64_t>("log_time");
  m.publish_time = in.integer<std::uint64_t>("publish_time");
  m.data = in.rest();
  return m;
}

Record parse_chunk(FieldReader& in) {
  Chunk c;
  c.message_start_time = in.integer<std::uint64_t>("message_start_time");
  c.message_end_time = in.integer<std::uint64_t>("message_end_time");
  c.uncompressed_size = in.integer<std::uint64_t>("uncompressed_size");
  c.uncompressed_crc = in.integer<std::uint32_t>("uncompressed_crc");
  c.compression = in.string("compression");
  c.records = in.bytes(in.integer<std::uint64_t>("records"), "records");
  return c;
}

Record parse_message_index(FieldReader& in) {
  MessageIndex m;
  m.channel_id = in.integer<std::uint16_t>("channel_id");
  FieldReader entries = in.group("records");
  while (!entries.done()) {
    const auto log_time = entries.integer<std::uint64_t>("records");
    m.records.emplace_back(log_time, entries.integer<std::uint64_t>("records"));
  }
  return m;
}

Record parse_chunk_index(FieldReader& in) {
  ChunkIndex c;
  c.message_start_time = in.integer<std::uint64_t>("message_start_time");
  c.message_end_time = in.integer<std::uint64_t>("message_end_time");
  c.chunk_start_offset = in.integer<std::uint64_t>("chunk_start_offset");
  c.chunk_length = in.integer<std::uint64_t>("chunk_length");
  c.message_index_offsets = id_map(in, "message_index_offsets");
  c.message_index_length = in.integer<std::uint64_t>("message_index_length");
  c.compression = in.string("compression");
  c.compressed_size = in.integer<std::uint64_t>("compressed_size");
  c.uncompressed_size = in.integer<std::uint64_t>("uncompressed_size");
  return c;
}

Record parse_attachment(FieldReader& in) {
  Attachment a;
  a.log_time = in.integer<std::uint64_t>("log_time");
  a.create_time = in.integer<std::uint64_t>("create_time");
  a.name = in.string("name");
  a.media_type = in.string("media_type");
  a.data = in.bytes(in.integer<std::uint64_t>("data"), "data");
  a.crc = in.integer<std::uint32_t>("crc");
  return a;
}

Record parse_attachment_index(FieldReader& in) {
  AttachmentIndex a;
  a.offset = in.integer<std::uint64_t>("offset");
  a.length = in.integer<std::uint64_t>("length");
  a.log_time = in.integer<std::uint64_t>("log_time");
  a.create_time = in.integer<std::uint64_t>("create_time");
  a.data_size = in.integer<std::uint64_t>("data_size");
  a.name = in.string("name");
  a.media_type = in.string("media_type");
  return a;
}

Record parse_statistics(FieldReader& in) {
  Statistics s;
  s.message_count = in.integer<std::uint64_t>("message_count");
  s.schema_count = in.integer<std::uint16_t>("schema_count");
  s.channel_count = in.integer<std::uint32_t>("channel_count");
  s.attachment_count = in.integer<std::uint32_t>("attachment_count");
  s.metadata_count = in.integer<std::uint32_t>("metadata_count");
  s.chunk_count = in.integer<std::uint32_t>("chunk_count");
  s.message_start_time = in.integer<std::uint64_t>("message_start_time");
  s.message_end_time = in.integer<std::uint64_t>("message_end_time");
  s.channel_message_counts = id_map(in, "channel_message_counts");
  return s;
}

Record parse_metadata(FieldReader& in) {
  Metadata m;
  m.name = in.string("name");
  m.metadata = string_map(in, "metadata");
  return m;
}

Record parse_metadata_index(FieldReader& in) {
  MetadataIndex m;
  m.offset = in.integer<std::uint64_t>("offset");
  m.length = in.integer<std::uint64_t>("length");
  m.name = in.string("name");
  return m;
}

Record parse_summary_offset(FieldReader& in) {
  SummaryOffset s;
  s.group_opcode = in.integer<std::uint8_t>("group_opcode");
  s.group_start = in.integer<std::uint64_t>("group_start");
  s.group_length = in.integer<std::uint64_t>("group_length");
  return s;
}

Record parse_known(Opcode opcode, FieldReader& in) {
  switch (opcode) {
    case Opcode::kHeader: {
      Header h;
      h.profile = in.string("profile");
      h.library = in.string("library");
      return h;
    }
    case Opcode::kFooter: {
      Footer f;
      f.summary_start = in.integer<std::uint64_t>("summary_start");
      f.summary_offset_start = in.integer<std::uint64_t>("summary_offset_start");
      f.summary_crc = in.integer<std::uint32_t>("summary_crc");
      return f;
    }
    case Opcode::kSchema:
      return parse_schema(in);
    case Opcode::kChannel:
      return parse_channel(in);
    case Opcode::kMessage:
      return parse_message(in);
    case Opcode::kChunk:
      return parse_chunk(in);
    case Opcode::kMessageIndex:
      return parse_message_index(in);
    case Opcode::kChunkIndex:
      return parse_chunk_index(in);
    case Opcode::kAttachment:
      return parse_attachment(in);
    case Opcode::kAttachmentIndex:
      return parse_attachment_index(in);
    case Opcode::kStatistics:
      return parse_statistics(in);
    case Opcode::kMetadata:
      return parse_metadata(in);
    case Opcode::kMetadataIndex:
      return parse_metadata_index(in);
    case Opcode::kSummaryOffset:
      return parse_summary_offset(in);
    case Opcode::kDataEnd:
      return DataEnd{in.integer<std::uint32_t>("data_section_crc")};
  }
  return UnknownRecord{};
}

}  // namespace

Record parse_record(std::uint8_t opcode, std::string_view content) {
  if (opcode < static_cast<std::uint8_t>(Opcode::kHeader) ||
      opcode > static_cast<std::uint8_t>(Opcode::kDataEnd)) {
    return UnknownRecord{opcode, content};
  }
  FieldReader in(content, record_name(opcode));
  return parse_known(static_cast<Opcode>(opcode), in);
}

RecordSpan record_at(std::string_view bytes, std::size_t at) {
  const std::size_t left = bytes.size() - at;
  if (left < kRecordPrefixBytes) {
    throw RecordError("the bytes end inside a record's opcode and length at byte " +
                      std::to_string(at));
  }
  RecordSpan span;
  span.opcode = static_cast<std::uint8_t>(bytes[at]);
  std::uint64_t length = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    length |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + 1 + i])) << (8U * i);
  }
  if (length > left - kRecordPrefixBytes) {
    throw RecordError(std::string(record_name(span.opcode)) + " record at byte " +
                      std::to_string(at) + " declares " + std::to_string(length) +
                      " bytes, more than the " + std::to_string(left - kRecordPrefixBytes) +
                      " left");
  }
  span.content = bytes.substr(at + kRecordPrefixBytes, length);
  span.end = at + kRecordPrefixBytes + length;
  return span;
}

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  return static_cast<std::uint32_t>(
      crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

std::string_view record_name(std::uint8_t opcode) {
  static constexpr std::string_view kNames[] = {
      "record 0x00", "Header",        "Footer",          "Schema",
      "Channel",     "Message",       "Chunk",           "MessageIndex",
      "ChunkIndex",  "Attachment",    "AttachmentIndex", "Statistics",
      "Metadata",    "MetadataIndex", "SummaryOffset",   "DataEnd"};
  if (opcode < std::size(kNames)) return kNames[opcode];
  return "unknown record";
}

std::string_view record_name(const Record& record) {
  if (const auto* unknown = std::get_if<UnknownRecord>(&record))
    return record_name(unknown->opcode);
  return record_name(static_cast<std::uint8_t>(record.index() + 1));
}

}  // namespace laserslam::mcap

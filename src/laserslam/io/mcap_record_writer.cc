// MCAP records to bytes: the inverse of mcap_record_parser.cc (same spec sections).
#include "laserslam/io/mcap_records.h"

namespace laserslam::mcap {
namespace {

class FieldWriter {
 public:
  template <typename T>
  void integer(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      out_.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8U * i)) & 0xFFU));
    }
  }
  void string(std::string_view text) {
    integer(static_cast<std::uint32_t>(text.size()));
    out_.append(text);
  }
  void long_bytes(std::string_view bytes) {
    integer(static_cast<std::uint64_t>(bytes.size()));
    out_.append(bytes);
  }
  void raw(std::string_view bytes) { out_.append(bytes); }
  void string_map(const std::map<std::string, std::string>& map) {
    FieldWriter entries;
    for (const auto& [key, value] : map) {
      entries.string(key);
      entries.string(value);
    }
    string(entries.out_);
  }
  void id_map(const std::map<std::uint16_t, std::uint64_t>& map) {
    FieldWriter entries;
    for (const auto& [key, value] : map) {
      entries.integer(key);
      entries.integer(value);
    }
    string(entries.out_);
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

void write_fields(FieldWriter& w, const Header& r) {
  w.string(r.profile);
  w.string(r.library);
}
void write_fields(FieldWriter& w, const Footer& r) {
  w.integer(r.summary_start);
  w.integer(r.summary_offset_start);
  w.integer(r.summary_crc);
}
void write_fields(FieldWriter& w, const Schema& r) {
  w.integer(r.id);
  w.string(r.name);
  w.string(r.encoding);
  w.string(r.data);
}
void write_fields(FieldWriter& w, const Channel& r) {
  w.integer(r.id);
  w.integer(r.schema_id);
  w.string(r.topic);
  w.string(r.message_encoding);
  w.string_map(r.metadata);
}
void write_fields(FieldWriter& w, const Message& r) {
  w.integer(r.channel_id);
  w.integer(r.sequence);
  w.integer(r.log_time);
  w.integer(r.publish_time);
  w.raw(r.data);
}
void write_fields(FieldWriter& w, const Chunk& r) {
  w.integer(r.message_start_time);
  w.integer(r.message_end_time);
  w.integer(r.uncompressed_size);
  w.integer(r.uncompressed_crc);
  w.string(r.compression);
  w.long_bytes(r.records);
}
void write_fields(FieldWriter& w, const MessageIndex& r) {
  w.integer(r.channel_id);
  w.integer(static_cast<std::uint32_t>(r.records.size() * 16));
  for (const auto& [log_time, offset] : r.records) {
    w.integer(log_time);
    w.integer(offset);
  }
}
void write_fields(FieldWriter& w, const ChunkIndex& r) {
  w.integer(r.message_start_time);
  w.integer(r.message_end_time);
  w.integer(r.chunk_start_offset);
  w.integer(r.chunk_length);
  w.id_map(r.message_index_offsets);
  w.integer(r.message_index_length);
  w.string(r.compression);
  w.integer(r.compressed_size);
  w.integer(r.uncompressed_size);
}
void write_fields(FieldWriter& w, const Attachment& r) {
  w.integer(r.log_time);
  w.integer(r.create_time);
  w.string(r.name);
  w.string(r.media_type);
  w.long_bytes(r.data);
  w.integer(r.crc);
}
void write_fields(FieldWriter& w, const AttachmentIndex& r) {
  w.integer(r.offset);
  w.integer(r.length);
  w.integer(r.log_time);
  w.integer(r.create_time);
  w.integer(r.data_size);
  w.string(r.name);
  w.string(r.media_type);
}
void write_fields(FieldWriter& w, const Statistics& r) {
  w.integer(r.message_count);
  w.integer(r.schema_count);
  w.integer(r.channel_count);
  w.integer(r.attachment_count);
  w.integer(r.metadata_count);
  w.integer(r.chunk_count);
  w.integer(r.message_start_time);
  w.integer(r.message_end_time);
  w.id_map(r.channel_message_counts);
}
void write_fields(FieldWriter& w, const Metadata& r) {
  w.string(r.name);
  w.string_map(r.metadata);
}
void write_fields(FieldWriter& w, const MetadataIndex& r) {
  w.integer(r.offset);
  w.integer(r.length);
  w.string(r.name);
}
void write_fields(FieldWriter& w, const SummaryOffset& r) {
  w.integer(r.group_opcode);
  w.integer(r.group_start);
  w.integer(r.group_length);
}
void write_fields(FieldWriter& w, const DataEnd& r) { w.integer(r.data_section_crc); }
void write_fields(FieldWriter& w, const UnknownRecord& r) { w.raw(r.content); }

}  // namespace

void append_record(std::string& out, const Record& record) {
  FieldWriter content;
  std::visit([&](const auto& r) { write_fields(content, r); }, record);
  const auto* unknown = std::get_if<UnknownRecord>(&record);
  const auto opcode =
      unknown != nullptr ? unknown->opcode : static_cast<std::uint8_t>(record.index() + 1);
  FieldWriter prefix;
  prefix.integer(opcode);
  prefix.integer(static_cast<std::uint64_t>(content.bytes().size()));
  out.append(prefix.bytes());
  out.append(content.bytes());
}

}  // namespace laserslam::mcap

#include "laserslam/io/mcap_stream.h"

#include "laserslam/common/error.h"
#include "laserslam/io/bag_compression.h"

namespace laserslam::mcap {
namespace {

std::uint64_t load_u64(std::string_view bytes, std::size_t at) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < 8; ++i)
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8U * i);
  return value;
}

std::string hex(std::uint32_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) text += kDigits[(value >> shift) & 0xFU];
  return text;
}

// Where the summary CRC starts (Footer, spec): the summary section, else the summary offset
// section, else the footer itself.
std::uint64_t summary_crc_start(const Footer& footer, std::uint64_t footer_offset) {
  if (footer.summary_start != 0) return footer.summary_start;
  if (footer.summary_offset_start != 0) return footer.summary_offset_start;
  return footer_offset;
}

}  // namespace

std::string_view decompress_chunk_records(const Chunk& chunk, std::vector<char>& buffer) {
  if (chunk.uncompressed_size > kMaxChunkBytes) {
    throw RecordError("uncompressed_size " + std::to_string(chunk.uncompressed_size) +
                      " is beyond the reader's limit of " + std::to_string(kMaxChunkBytes));
  }
  if (chunk.compression.empty() && chunk.records.size() != chunk.uncompressed_size) {
    throw RecordError("uncompressed chunk holds " + std::to_string(chunk.records.size()) +
                      " bytes, its uncompressed_size is " +
                      std::to_string(chunk.uncompressed_size));
  }
  if (chunk.compression.empty() && chunk.uncompressed_crc == 0) return chunk.records;
  std::string_view records = chunk.records;
  if (!chunk.compression.empty()) {
    if (const std::string problem =
            decompress_chunk(ChunkContainer::kMcap, chunk.compression, chunk.records,
                             chunk.uncompressed_size, buffer);
        !problem.empty()) {
      throw RecordError(problem);
    }
    records = std::string_view(buffer.data(), buffer.size());
  }
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = crc32(records);
    if (crc != chunk.uncompressed_crc) {
      throw RecordError("CRC mismatch: the records' CRC-32 is " + hex(crc) +
                        ", the chunk's uncompressed_crc " + hex(chunk.uncompressed_crc));
    }
  }
  return records;
}

RecordStream::RecordStream(std::string name, std::string_view file)
    : name_(std::move(name)), file_(file) {
  if (file_.size() < kMagic.size() || file_.substr(0, kMagic.size()) != kMagic) {
    fail(0, "magic", "not an MCAP file (it does not start with the MCAP magic bytes)");
  }
  complete_ =
      file_.size() >= 2 * kMagic.size() && file_.substr(file_.size() - kMagic.size()) == kMagic;
  at_ = kMagic.size();
}

void RecordStream::fail(std::uint64_t offset, std::string_view what,
                        const std::string& message) const {
  throw InputError(name_, 0, std::string(what) + " at byte " + std::to_string(offset), message);
}

void RecordStream::stop_at_cut(std::string_view what) {
  warnings_.push_back(name_ + ": the file ends inside " + std::string(what) + " at byte " +
                      std::to_string(at_) + " (cut off while being written?): read up to its " +
                      "last whole record");
  done_ = true;
}

std::optional<Record> RecordStream::next() {
  while (!done_) {
    std::optional<Record> record = chunk_records_.empty() ? next_top_level() : next_in_chunk();
    if (record) return record;
  }
  return std::nullopt;
}

std::optional<Record> RecordStream::next_in_chunk() {
  if (chunk_at_ == chunk_records_.size()) {
    chunk_records_ = {};
    return std::nullopt;
  }
  try {
    const RecordSpan span = record_at(chunk_records_, chunk_at_);
    chunk_at_ = span.end;
    return parse_record(span.opcode, span.content);
  } catch (const RecordError& error) {
    fail(record_offset_, "Chunk", std::string("in its records: ") + error.what());
  }
}

std::optional<Record> RecordStream::next_top_level() {
  const std::uint64_t left = file_.size() - at_;
  if (left < kRecordPrefixBytes) {
    if (!complete_) {
      stop_at_cut("a record's opcode and length");
      return std::nullopt;
    }
    fail(at_, "record", "the file ends before its Footer record");
  }
  const auto opcode = static_cast<std::uint8_t>(file_[at_]);
  const std::uint64_t length = load_u64(file_, at_ + 1);
  if (length > left - kRecordPrefixBytes) {
    if (!complete_) {
      stop_at_cut("a " + std::string(record_name(opcode)) + " record");
      return std::nullopt;
    }
    fail(at_, record_name(opcode),
         "its declared length of " + std::to_string(length) + " bytes runs past the end of the " +
             "file (" + std::to_string(left - kRecordPrefixBytes) + " bytes left)");
  }
  record_offset_ = at_;
  const std::string_view content = file_.substr(at_ + kRecordPrefixBytes, length);
  at_ += kRecordPrefixBytes + length;
  Record record;
  try {
    record = parse_record(opcode, content);
    check(record, content);
  } catch (const RecordError& error) {
    fail(record_offset_, record_name(opcode), error.what());
  }
  if (std::holds_alternative<Chunk>(record)) {
    chunk_at_ = 0;
    return std::nullopt;  // its records come next
  }
  return record;
}

void RecordStream::check(const Record& record, std::string_view content) {
  if (const auto* chunk = std::get_if<Chunk>(&record)) {
    chunk_records_ = decompress_chunk_records(*chunk, chunk_buffer_);
  } else if (const auto* attachment = std::get_if<Attachment>(&record)) {
    // The crc covers the fields before it: log_time .. data.
    const std::size_t covered =
        32 + attachment->name.size() + attachment->media_type.size() + attachment->data.size();
    const std::uint32_t crc = crc32(content.substr(0, covered));
    if (attachment->crc != 0 && crc != attachment->crc) {
      throw RecordError("CRC mismatch: the attachment's CRC-32 is " + hex(crc) +
                        ", its crc field " + hex(attachment->crc));
    }
  } else if (const auto* data_end = std::get_if<DataEnd>(&record)) {
    const std::uint32_t crc = crc32(file_.substr(0, record_offset_));
    if (data_end->data_section_crc != 0 && crc != data_end->data_section_crc) {
      throw RecordError("CRC mismatch: the data section's CRC-32 is " + hex(crc) +
                        ", data_section_crc " + hex(data_end->data_section_crc));
    }
  } else if (const auto* footer = std::get_if<Footer>(&record)) {
    const std::uint64_t start = summary_crc_start(*footer, record_offset_);
    const std::uint64_t end = record_offset_ + kRecordPrefixBytes + 16;
    if (footer->summary_crc != 0) {
      if (start > record_offset_) throw RecordError("summary_start is after the footer");
      const std::uint32_t crc = crc32(file_.substr(start, end - start));
      if (crc != footer->summary_crc) {
        throw RecordError("CRC mismatch: the summary's CRC-32 is " + hex(crc) + ", summary_crc " +
                          hex(footer->summary_crc));
      }
    }
    if (file_.size() - at_ != kMagic.size() || file_.substr(at_) != kMagic) {
      throw RecordError("the Footer is not followed by the closing magic bytes and the end");
    }
    done_ = true;
  }
}

}  // namespace laserslam::mcap

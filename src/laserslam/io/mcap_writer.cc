#include "laserslam/io/mcap_writer.h"

#include <algorithm>

#include "laserslam/io/bag_compression.h"

namespace laserslam::mcap {

Writer::Writer(std::ostream& out, WriterOptions options) : out_(out), options_(std::move(options)) {
  emit_bytes(kMagic);
  emit(Header{options_.profile, options_.library});
}

void Writer::emit_bytes(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc32(bytes, data_crc_);
  offset_ += bytes.size();
}

void Writer::emit(const Record& record) {
  std::string bytes;
  append_record(bytes, record);
  emit_bytes(bytes);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  Schema schema{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  emit(schema);
  schemas_.push_back(std::move(schema));
  ++statistics_.schema_count;
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  std::map<std::string, std::string> metadata) {
  Channel channel{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic,
                  message_encoding, std::move(metadata)};
  emit(channel);
  channels_.push_back(std::move(channel));
  ++statistics_.channel_count;
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data) {
  if (chunk_.empty()) {
    chunk_start_ = log_time_ns;
    chunk_end_ = log_time_ns;
  }
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  auto& index = chunk_indexes_by_channel_[channel_id];
  index.channel_id = channel_id;
  index.records.emplace_back(log_time_ns, chunk_.size());
  append_record(chunk_,
                Message{channel_id, sequences_[channel_id]++, log_time_ns, log_time_ns, data});
  if (statistics_.message_count == 0 || log_time_ns < statistics_.message_start_time)
    statistics_.message_start_time = log_time_ns;
  statistics_.message_end_time = std::max(statistics_.message_end_time, log_time_ns);
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  const std::string compressed = zstd_compress(chunk_, options_.zstd_level);
  ChunkIndex index;
  index.message_start_time = chunk_start_;
  index.message_end_time = chunk_end_;
  index.chunk_start_offset = offset_;
  index.compression = "zstd";
  index.compressed_size = compressed.size();
  index.uncompressed_size = chunk_.size();
  emit(Chunk{chunk_start_, chunk_end_, chunk_.size(), crc32(chunk_), "zstd", compressed});
  index.chunk_length = offset_ - index.chunk_start_offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, message_index] : chunk_indexes_by_channel_) {
    index.message_index_offsets[channel] = offset_;
    emit(message_index);
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_.clear();
  chunk_indexes_by_channel_.clear();
}

void Writer::flush() {
  flush_chunk();
  out_.flush();
}

void Writer::finish() {
  if (finished_) return;
  finished_ = true;
  flush_chunk();
  emit(DataEnd{data_crc_});
  // The summary: one group of records per opcode, each listed in the summary offsets.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<SummaryOffset> offsets;
  auto group = [&](Opcode opcode, const auto& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& record : records) append_record(summary, record);
    offsets.push_back(
        {static_cast<std::uint8_t>(opcode), start, summary_start + summary.size() - start});
  };
  group(Opcode::kSchema, schemas_);
  group(Opcode::kChannel, channels_);
  group(Opcode::kStatistics, std::vector<Statistics>{statistics_});
  group(Opcode::kChunkIndex, chunk_indexes_);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& offset : offsets) append_record(summary, offset);
  // The footer's CRC covers the summary, the summary offsets and the footer up to the CRC.
  std::string footer;
  append_record(footer, Footer{summary_start, summary_offset_start, 0});
  const std::uint32_t summary_crc =
      crc32(std::string_view(footer).substr(0, footer.size() - 4), crc32(summary));
  footer.clear();
  append_record(footer, Footer{summary_start, summary_offset_start, summary_crc});
  emit_bytes(summary);
  emit_bytes(footer);
  emit_bytes(kMagic);
  out_.flush();
}

}  // namespace laserslam::mcap

#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/mcap_records.h"

namespace laserslam::mcap {

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "laserslam";
  // Messages are gathered into chunks of about this many bytes, each zstd-compressed.
  std::size_t chunk_bytes = 1U << 20U;
  int zstd_level = 3;
};

// Writes an MCAP file the way readers index it fastest (https://mcap.dev/spec): Header; Schema
// and Channel records as they are added; messages in zstd chunks, each followed by its Message
// Index records; Data End with the data section's CRC; then the summary (schemas, channels,
// statistics, chunk indexes), the summary offsets and the Footer with the summary's CRC. Every
// chunk carries its CRC. Write to an AtomicFile's stream, so a failed run leaves no file.
class Writer {
 public:
  explicit Writer(std::ostream& out, WriterOptions options = {});
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            std::map<std::string, std::string> metadata = {});
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data);
  // Ends the open chunk (written whole, with its message indexes) and flushes the stream, so
  // that the file ends at a whole record (a recording read while it grows).
  void flush();
  // Closes the data section and writes summary, footer and magic. Call once, at the end.
  void finish();
  const Statistics& statistics() const { return statistics_; }
  const std::vector<Channel>& channels() const { return channels_; }
  const std::vector<Schema>& schemas() const { return schemas_; }

 private:
  void emit(const Record& record);
  void emit_bytes(std::string_view bytes);
  void flush_chunk();

  std::ostream& out_;
  WriterOptions options_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics statistics_;
  std::map<std::uint16_t, std::uint32_t> sequences_;
  // The open chunk.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0;
  std::uint64_t chunk_end_ = 0;
  std::map<std::uint16_t, MessageIndex> chunk_indexes_by_channel_;
  bool finished_ = false;
};

}  // namespace laserslam::mcap

#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/mcap_records.h"

namespace laserslam::mcap {

// Decompressed chunks larger than this are refused (a corrupt size must not allocate gigabytes;
// writers use chunks of a few MiB).
inline constexpr std::uint64_t kMaxChunkBytes = 1ULL << 30U;

// Checks a Chunk record and decompresses its records into `buffer` (CRC checked when the chunk
// has one). Returns the records' bytes; throws RecordError saying what is wrong.
std::string_view decompress_chunk_records(const Chunk& chunk, std::vector<char>& buffer);

// Reads an MCAP file front to back, record by record ("streamed reading", as for a file still
// being written or one without a summary), from its bytes (a mapped file or any buffer).
//
// Chunk records are replaced by the records they hold. CRCs are checked where the writer gave
// them: chunks, attachments, the data section (Data End) and the summary (Footer). A file cut
// off (no trailing magic) is read up to its last whole record and then ends with a warning; in a
// complete file, a record that overruns its container is an error. Errors throw InputError
// naming `name` and the record ("f.mcap: Chunk at byte 4117: ...").
class RecordStream {
 public:
  RecordStream(std::string name, std::string_view file);

  // The next record, nullopt at the end (after Footer and magic) or at the cut of a truncated
  // file. Views in the record stay valid until the next call.
  std::optional<Record> next();

  // Byte offset in the file of the record last returned (for one from a chunk: the chunk's).
  std::uint64_t record_offset() const { return record_offset_; }
  // Bytes of the file passed so far.
  std::uint64_t position() const { return at_; }
  // Whether the file ends with the trailing magic (false: cut off while being written).
  bool complete() const { return complete_; }
  // What was wrong but not fatal (a cut-off file); empty when the file was whole.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::optional<Record> next_in_chunk();
  std::optional<Record> next_top_level();
  void check(const Record& record, std::string_view content);
  void stop_at_cut(std::string_view what);
  [[noreturn]] void fail(std::uint64_t offset, std::string_view what,
                         const std::string& message) const;

  std::string name_;
  std::string_view file_;
  bool complete_ = false;
  bool done_ = false;
  std::uint64_t at_ = 0;
  std::uint64_t record_offset_ = 0;
  std::vector<char> chunk_buffer_;
  std::string_view chunk_records_;
  std::size_t chunk_at_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace laserslam::mcap

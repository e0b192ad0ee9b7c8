#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/mcap_records.h"
#include "laserslam/io/mcap_stream.h"

namespace laserslam::mcap {

// An MCAP file's header and summary (https://mcap.dev/spec, "Summary Section"): read on
// construction from the file's bytes. A complete file with a summary gives its schemas,
// channels, chunk indexes and statistics; a file without one (or cut off, so without a footer)
// gives only its header, and its messages are streamed. Attachments and metadata are skipped:
// laserslam reads messages. Errors throw InputError naming `name` and the record.
class McapFile {
 public:
  McapFile(std::string name, std::string_view file);

  const std::string& name() const { return name_; }
  std::string_view bytes() const { return file_; }
  const Header& header() const { return header_; }
  bool has_summary() const { return has_summary_; }
  // True when messages are read through the chunk indexes (a summary that lists chunks).
  bool indexed() const { return !chunk_indexes_.empty(); }

  // From the summary; MessageReader adds those it meets in the data.
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::optional<Statistics>& statistics() const { return statistics_; }

 private:
  void read_header();
  void read_summary();
  void add_summary_record(std::uint64_t offset, const Record& record);
  [[noreturn]] void fail(std::uint64_t offset, std::string_view what,
                         const std::string& message) const;

  std::string name_;
  std::string_view file_;
  Header header_;
  bool has_summary_ = false;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::optional<Statistics> statistics_;
};

// The messages of an MCAP file in log_time order. Indexed files: chunk by chunk in order of their
// start time, each loaded when the reading reaches it, messages of overlapping chunks merged by
// log_time (then file order). Other files: streamed in file order (RecordStream), which is what a
// recorder writes; a cut-off file ends at its last whole record with a warning. A message's data
// stays valid until the next call to next().
class MessageReader {
 public:
  explicit MessageReader(const McapFile& file);
  ~MessageReader();

  std::optional<Message> next();

  // Schemas and channels known so far (the summary's, then those met in the data).
  const Schema* schema(std::uint16_t id) const;
  const Channel* channel(std::uint16_t id) const;
  double fraction_consumed() const;
  const std::vector<std::string>& warnings() const;

 private:
  struct Pending;
  struct PendingOrder {
    bool operator()(const Pending& a, const Pending& b) const;
  };

  std::optional<Message> next_streamed();
  std::optional<Message> next_indexed();
  void load_chunk(const ChunkIndex& index);
  // Schema and Channel records add to the known ones; a message must name a known channel.
  void learn(const Record& record);
  void check_channel(std::uint64_t offset, const Message& message) const;

  const McapFile& file_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::unique_ptr<RecordStream> stream_;  // files without chunk indexes
  std::vector<std::size_t> chunk_order_;  // chunk indexes by message_start_time
  std::size_t chunks_loaded_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, PendingOrder> pending_;
  std::shared_ptr<const std::vector<char>> current_;  // keeps the last message's data alive
  std::vector<std::string> warnings_;
};

}  // namespace laserslam::mcap

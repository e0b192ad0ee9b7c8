#include "laserslam/io/mcap_file.h"

#include <algorithm>

#include "laserslam/common/error.h"

namespace laserslam::mcap {
namespace {

constexpr std::size_t kFooterRecordBytes = kRecordPrefixBytes + kFooterContentBytes;

}  // namespace

McapFile::McapFile(std::string name, std::string_view file) : name_(std::move(name)), file_(file) {
  if (file_.size() < kMagic.size() || file_.substr(0, kMagic.size()) != kMagic) {
    fail(0, "magic", "not an MCAP file (it does not start with the MCAP magic bytes)");
  }
  read_header();
  read_summary();
}

void McapFile::fail(std::uint64_t offset, std::string_view what, const std::string& message) const {
  throw InputError(name_, 0, std::string(what) + " at byte " + std::to_string(offset), message);
}

void McapFile::read_header() {
  if (file_.size() < kMagic.size() + kRecordPrefixBytes) return;  // cut off: streamed, warned
  try {
    const RecordSpan span = record_at(file_, kMagic.size());
    if (span.opcode != static_cast<std::uint8_t>(Opcode::kHeader)) {
      fail(kMagic.size(), record_name(span.opcode), "the first record is not a Header");
    }
    header_ = std::get<Header>(parse_record(span.opcode, span.content));
  } catch (const RecordError& error) {
    // A file cut off inside its header is streamed (and warned about); in a whole file it is bad.
    const bool complete =
        file_.size() >= 2 * kMagic.size() && file_.substr(file_.size() - kMagic.size()) == kMagic;
    if (complete) fail(kMagic.size(), "Header", error.what());
  }
}

void McapFile::read_summary() {
  // A complete file ends with Footer and magic; one cut off while recording has neither.
  if (file_.size() < 2 * kMagic.size() + kFooterRecordBytes ||
      file_.substr(file_.size() - kMagic.size()) != kMagic) {
    return;
  }
  const std::size_t footer_offset = file_.size() - kMagic.size() - kFooterRecordBytes;
  Footer footer;
  try {
    // Another record there may declare any length (libFuzzer's finding): record_at checks it.
    const RecordSpan span = record_at(file_.substr(0, file_.size() - kMagic.size()), footer_offset);
    if (span.opcode != static_cast<std::uint8_t>(Opcode::kFooter) ||
        span.content.size() != kFooterContentBytes) {
      fail(footer_offset, "Footer", "no Footer record before the closing magic bytes");
    }
    footer = std::get<Footer>(parse_record(span.opcode, span.content));
  } catch (const RecordError& error) {
    fail(footer_offset, "Footer", error.what());
  }
  if (footer.summary_start == 0) return;
  const std::uint64_t end =
      footer.summary_offset_start != 0 ? footer.summary_offset_start : footer_offset;
  if (footer.summary_start < kMagic.size() || footer.summary_start > end || end > footer_offset) {
    fail(footer_offset, "Footer",
         "summary_start " + std::to_string(footer.summary_start) + " and summary_offset_start " +
             std::to_string(footer.summary_offset_start) + " do not lie before the footer");
  }
  if (footer.summary_crc != 0) {
    const std::string_view covered = file_.substr(
        footer.summary_start, footer_offset + kRecordPrefixBytes + 16 - footer.summary_start);
    if (crc32(covered) != footer.summary_crc) {
      fail(footer_offset, "Footer", "CRC mismatch: the summary's CRC-32 differs from summary_crc");
    }
  }
  const std::string_view summary = file_.substr(0, end);
  for (std::size_t at = footer.summary_start; at < end;) {
    try {
      const RecordSpan record = record_at(summary, at);
      add_summary_record(at, parse_record(record.opcode, record.content));
      at = record.end;
    } catch (const RecordError& error) {
      fail(at, "summary record", error.what());
    }
  }
  has_summary_ = true;
}

void McapFile::add_summary_record(std::uint64_t offset, const Record& record) {
  if (const auto* schema = std::get_if<Schema>(&record)) {
    if (schema->id != 0) schemas_[schema->id] = *schema;
  } else if (const auto* channel = std::get_if<Channel>(&record)) {
    channels_[channel->id] = *channel;
  } else if (const auto* index = std::get_if<ChunkIndex>(&record)) {
    if (index->chunk_start_offset > file_.size() ||
        index->chunk_length > file_.size() - index->chunk_start_offset) {
      fail(offset, "ChunkIndex",
           "its chunk at byte " + std::to_string(index->chunk_start_offset) + " of " +
               std::to_string(index->chunk_length) + " bytes runs past the end of the file (" +
               std::to_string(file_.size()) + " bytes)");
    }
    chunk_indexes_.push_back(*index);
  } else if (const auto* statistics = std::get_if<Statistics>(&record)) {
    statistics_ = *statistics;
  }
  // Attachment and metadata indexes: laserslam reads messages only.
}

struct MessageReader::Pending {
  Message message;
  std::size_t chunk = 0;                            // load order of its chunk
  std::size_t sequence = 0;                         // order within the chunk
  std::shared_ptr<const std::vector<char>> buffer;  // keeps message.data alive
};

bool MessageReader::PendingOrder::operator()(const Pending& a, const Pending& b) const {
  // priority_queue keeps the greatest on top: "a after b" puts the earliest first.
  if (a.message.log_time != b.message.log_time) return a.message.log_time > b.message.log_time;
  if (a.chunk != b.chunk) return a.chunk > b.chunk;
  return a.sequence > b.sequence;
}

MessageReader::MessageReader(const McapFile& file)
    : file_(file), schemas_(file.schemas()), channels_(file.channels()) {
  if (!file_.indexed()) {
    stream_ = std::make_unique<RecordStream>(file_.name(), file_.bytes());
    return;
  }
  const auto& indexes = file_.chunk_indexes();
  chunk_order_.reserve(indexes.size());
  for (std::size_t i = 0; i < indexes.size(); ++i) chunk_order_.push_back(i);
  std::stable_sort(chunk_order_.begin(), chunk_order_.end(), [&](std::size_t a, std::size_t b) {
    return indexes[a].message_start_time < indexes[b].message_start_time;
  });
}

MessageReader::~MessageReader() = default;

const Schema* MessageReader::schema(std::uint16_t id) const {
  const auto it = schemas_.find(id);
  return it == schemas_.end() ? nullptr : &it->second;
}

const Channel* MessageReader::channel(std::uint16_t id) const {
  const auto it = channels_.find(id);
  return it == channels_.end() ? nullptr : &it->second;
}

const std::vector<std::string>& MessageReader::warnings() const {
  return stream_ ? stream_->warnings() : warnings_;
}

double MessageReader::fraction_consumed() const {
  if (stream_) {
    if (file_.bytes().empty()) return 1.0;
    return static_cast<double>(stream_->position()) / static_cast<double>(file_.bytes().size());
  }
  if (chunk_order_.empty()) return 1.0;
  return static_cast<double>(chunks_loaded_) / static_cast<double>(chunk_order_.size());
}

std::optional<Message> MessageReader::next() { return stream_ ? next_streamed() : next_indexed(); }

void MessageReader::learn(const Record& record) {
  if (const auto* schema = std::get_if<Schema>(&record)) {
    if (schema->id != 0) schemas_.try_emplace(schema->id, *schema);
  } else if (const auto* channel = std::get_if<Channel>(&record)) {
    // Its schema may come in a chunk read later (chunks are read in time order): the reader of
    // the message asks for it.
    channels_.try_emplace(channel->id, *channel);
  }
}

void MessageReader::check_channel(std::uint64_t offset, const Message& message) const {
  if (channels_.count(message.channel_id) == 0) {
    throw InputError(
        file_.name(), 0, "Message at byte " + std::to_string(offset),
        "channel_id " + std::to_string(message.channel_id) + " has no Channel record before it");
  }
}

std::optional<Message> MessageReader::next_streamed() {
  while (auto record = stream_->next()) {
    learn(*record);
    if (const auto* message = std::get_if<Message>(&*record)) {
      check_channel(stream_->record_offset(), *message);
      return *message;
    }
  }
  return std::nullopt;
}

void MessageReader::load_chunk(const ChunkIndex& index) {
  const std::uint64_t offset = index.chunk_start_offset;
  auto fail = [&](const std::string& message) -> void {
    throw InputError(file_.name(), 0, "Chunk at byte " + std::to_string(offset), message);
  };
  auto buffer = std::make_shared<std::vector<char>>();
  try {
    const RecordSpan span = record_at(file_.bytes(), offset);
    if (span.opcode != static_cast<std::uint8_t>(Opcode::kChunk)) {
      fail("its chunk index points at a " + std::string(record_name(span.opcode)) + " record");
    }
    const auto chunk = std::get<Chunk>(parse_record(span.opcode, span.content));
    const std::string_view records = decompress_chunk_records(chunk, *buffer);
    std::size_t sequence = 0;
    for (std::size_t at = 0; at < records.size();) {
      const RecordSpan inner = record_at(records, at);
      at = inner.end;
      const Record record = parse_record(inner.opcode, inner.content);
      learn(record);
      if (const auto* message = std::get_if<Message>(&record)) {
        check_channel(offset, *message);
        pending_.push({*message, chunks_loaded_, sequence++, buffer});
      }
    }
  } catch (const RecordError& error) {
    fail(error.what());
  }
  ++chunks_loaded_;
}

std::optional<Message> MessageReader::next_indexed() {
  // Chunks may overlap in time: before handing out the earliest pending message, load every
  // chunk that starts no later than it.
  const auto& indexes = file_.chunk_indexes();
  while (chunks_loaded_ < chunk_order_.size() &&
         (pending_.empty() || indexes[chunk_order_[chunks_loaded_]].message_start_time <=
                                  pending_.top().message.log_time)) {
    load_chunk(indexes[chunk_order_[chunks_loaded_]]);
  }
  if (pending_.empty()) return std::nullopt;
  const Pending& top = pending_.top();
  current_ = top.buffer;
  const Message message = top.message;
  pending_.pop();
  return message;
}

}  // namespace laserslam::mcap

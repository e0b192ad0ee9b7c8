#include "laserslam/io/mcap_storage.h"

#include <algorithm>

#include "laserslam/common/error.h"

namespace laserslam {

McapStorage::McapStorage(std::string path)
    : name_(std::move(path)), mapped_(std::make_unique<MappedFile>(name_)) {
  bytes_ = mapped_->bytes();
  open();
}

McapStorage::McapStorage(std::string name, std::string_view bytes)
    : name_(std::move(name)), bytes_(bytes) {
  open();
}

McapStorage::~McapStorage() = default;

void McapStorage::open() {
  file_ = std::make_unique<mcap::McapFile>(name_, bytes_);
  const auto& statistics = file_->statistics();
  if (file_->has_summary() && statistics && !file_->channels().empty()) {
    for (const auto& [id, channel] : file_->channels()) {
      const auto schema = file_->schemas().find(channel.schema_id);
      add_channel(channel, schema == file_->schemas().end() ? nullptr : &schema->second);
      const auto count = statistics->channel_message_counts.find(id);
      if (count != statistics->channel_message_counts.end()) {
        auto& messages = topics_[topic_of_channel_[id]].messages;
        messages = messages.value_or(0) + count->second;
      }
    }
    if (statistics->message_count > 0)
      time_range_ = {statistics->message_start_time, statistics->message_end_time};
  } else {
    scan_for_topics();
  }
  reader_ = std::make_unique<mcap::MessageReader>(*file_);
}

void McapStorage::add_channel(const mcap::Channel& channel, const mcap::Schema* schema) {
  if (topic_of_channel_.count(channel.id) != 0) return;
  const auto same = std::find_if(topics_.begin(), topics_.end(),
                                 [&](const Ros2Topic& t) { return t.name == channel.topic; });
  if (same != topics_.end()) {
    topic_of_channel_[channel.id] = static_cast<std::size_t>(same - topics_.begin());
    return;
  }
  Ros2Topic topic;
  topic.name = channel.topic;
  topic.serialization = channel.message_encoding;
  if (schema != nullptr) {
    topic.type = schema->name;
    topic.schema_encoding = schema->encoding;
    topic.schema = schema->data;
  }
  topic_of_channel_[channel.id] = topics_.size();
  topics_.push_back(std::move(topic));
}

// No summary to list the topics: read the file once, counting.
void McapStorage::scan_for_topics() {
  mcap::MessageReader scan(*file_);
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t first = UINT64_MAX;
  std::uint64_t last = 0;
  while (const auto message = scan.next()) {
    if (topic_of_channel_.count(message->channel_id) == 0) {
      add_channel(*scan.channel(message->channel_id),
                  scan.schema(scan.channel(message->channel_id)->schema_id));
    }
    ++counts[message->channel_id];
    first = std::min(first, message->log_time);
    last = std::max(last, message->log_time);
  }
  for (auto& topic : topics_) topic.messages = 0;
  for (const auto& [id, count] : counts) *topics_[topic_of_channel_[id]].messages += count;
  if (first <= last) time_range_ = {first, last};
}

std::optional<Ros2Message> McapStorage::next() {
  const auto message = reader_->next();
  if (!message) return std::nullopt;
  if (topic_of_channel_.count(message->channel_id) == 0) {
    const mcap::Channel* channel = reader_->channel(message->channel_id);
    add_channel(*channel, reader_->schema(channel->schema_id));
  }
  return Ros2Message{topic_of_channel_.at(message->channel_id), message->log_time, message->data};
}

}  // namespace laserslam

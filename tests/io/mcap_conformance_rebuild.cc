#include "io/mcap_conformance_rebuild.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "laserslam/io/mcap_records.h"

namespace laserslam::testing {
namespace {

using nlohmann::json;

// A .json record's fields by name.
class Fields {
 public:
  explicit Fields(const json& record) {
    for (const auto& field : record["fields"]) fields_[field[0]] = field[1];
  }
  std::uint64_t number(const std::string& name) const {
    return std::stoull(fields_.at(name).get<std::string>());
  }
  std::string text(const std::string& name) const { return fields_.at(name); }
  std::string bytes(const std::string& name) const {
    std::string out;
    for (const auto& byte : fields_.at(name))
      out.push_back(static_cast<char>(std::stoi(byte.get<std::string>())));
    return out;
  }
  std::map<std::string, std::string> strings(const std::string& name) const {
    return fields_.at(name).get<std::map<std::string, std::string>>();
  }
  std::map<std::uint16_t, std::uint64_t> ids(const std::string& name) const {
    std::map<std::uint16_t, std::uint64_t> map;
    for (const auto& [key, value] : fields_.at(name).items())
      map[static_cast<std::uint16_t>(std::stoul(key))] = std::stoull(value.get<std::string>());
    return map;
  }

 private:
  std::map<std::string, json> fields_;
};

// Byte fields of the records are views: `storage` keeps their bytes.
mcap::Record record_from_json(const json& record, std::vector<std::string>& storage) {
  const Fields f(record);
  const std::string type = record["type"];
  auto u16 = [&](const char* name) { return static_cast<std::uint16_t>(f.number(name)); };
  auto u32 = [&](const char* name) { return static_cast<std::uint32_t>(f.number(name)); };
  auto view = [&](const char* name) -> std::string_view {
    storage.push_back(f.bytes(name));
    return storage.back();
  };
  if (type == "Header") return mcap::Header{f.text("profile"), f.text("library")};
  if (type == "Footer")
    return mcap::Footer{f.number("summary_start"), f.number("summary_offset_start"),
                        u32("summary_crc")};
  if (type == "Schema")
    return mcap::Schema{u16("id"), f.text("name"), f.text("encoding"), f.bytes("data")};
  if (type == "Channel")
    return mcap::Channel{u16("id"), u16("schema_id"), f.text("topic"), f.text("message_encoding"),
                         f.strings("metadata")};
  if (type == "Message")
    return mcap::Message{u16("channel_id"), u32("sequence"), f.number("log_time"),
                         f.number("publish_time"), view("data")};
  if (type == "ChunkIndex")
    return mcap::ChunkIndex{f.number("message_start_time"), f.number("message_end_time"),
                            f.number("chunk_start_offset"), f.number("chunk_length"),
                            f.ids("message_index_offsets"), f.number("message_index_length"),
                            f.text("compression"),          f.number("compressed_size"),
                            f.number("uncompressed_size")};
  if (type == "Attachment")
    return mcap::Attachment{f.number("log_time"), f.number("create_time"),
                            f.text("name"),       f.text("media_type"),
                            view("data"),         0};
  if (type == "AttachmentIndex")
    return mcap::AttachmentIndex{
        f.number("offset"),    f.number("length"), f.number("log_time"), f.number("create_time"),
        f.number("data_size"), f.text("name"),     f.text("media_type")};
  if (type == "Statistics")
    return mcap::Statistics{f.number("message_count"),      u16("schema_count"),
                            u32("channel_count"),           u32("attachment_count"),
                            u32("metadata_count"),          u32("chunk_count"),
                            f.number("message_start_time"), f.number("message_end_time"),
                            f.ids("channel_message_counts")};
  if (type == "Metadata") return mcap::Metadata{f.text("name"), f.strings("metadata")};
  if (type == "MetadataIndex")
    return mcap::MetadataIndex{f.number("offset"), f.number("length"), f.text("name")};
  if (type == "SummaryOffset")
    return mcap::SummaryOffset{static_cast<std::uint8_t>(f.number("group_opcode")),
                               f.number("group_start"), f.number("group_length")};
  if (type == "DataEnd") return mcap::DataEnd{u32("data_section_crc")};
  throw std::runtime_error("unknown record type " + type);
}

// The generator's record builder with padding appends 01 FF FF to every record that may grow
// (all but Message, Chunk, Footer and Data End, whose layout cannot).
void write(std::string& out, const mcap::Record& record, bool pad) {
  const std::size_t start = out.size();
  mcap::append_record(out, record);
  const bool fixed = std::holds_alternative<mcap::Message>(record) ||
                     std::holds_alternative<mcap::Chunk>(record) ||
                     std::holds_alternative<mcap::Footer>(record) ||
                     std::holds_alternative<mcap::DataEnd>(record);
  if (!pad || fixed) return;
  out.append("\x01\xff\xff", 3);
  std::uint64_t length = out.size() - start - mcap::kRecordPrefixBytes;
  for (std::size_t i = 0; i < 8; ++i, length >>= 8U)
    out[start + 1 + i] = static_cast<char>(length & 0xFFU);
}

// Attachments carry the CRC of their fields, which the .json leaves out.
mcap::Record with_crc(mcap::Record record) {
  if (auto* attachment = std::get_if<mcap::Attachment>(&record)) {
    std::string bytes;
    mcap::append_record(bytes, record);
    const std::string_view fields(bytes.data() + mcap::kRecordPrefixBytes,
                                  bytes.size() - mcap::kRecordPrefixBytes - 4);
    attachment->crc = mcap::crc32(fields);
  }
  return record;
}

// Schema, Channel and Message records in one uncompressed chunk (unpadded: the generator's chunk
// builder has its own record builder), followed by one message index per channel.
void write_chunk(std::string& out, const std::vector<mcap::Record>& records, bool message_index,
                 bool pad) {
  std::string contents;
  std::vector<std::uint16_t> channel_order;
  std::map<std::uint16_t, mcap::MessageIndex> indexes;
  mcap::Chunk chunk;
  bool first = true;
  for (const auto& record : records) {
    if (const auto* channel = std::get_if<mcap::Channel>(&record)) {
      if (indexes.count(channel->id) == 0) channel_order.push_back(channel->id);
      indexes[channel->id].channel_id = channel->id;
    }
    if (const auto* message = std::get_if<mcap::Message>(&record)) {
      if (indexes.count(message->channel_id) == 0) channel_order.push_back(message->channel_id);
      indexes[message->channel_id].channel_id = message->channel_id;
      indexes[message->channel_id].records.emplace_back(message->log_time, contents.size());
      if (first || message->log_time < chunk.message_start_time)
        chunk.message_start_time = message->log_time;
      if (first || message->log_time > chunk.message_end_time)
        chunk.message_end_time = message->log_time;
      first = false;
    }
    mcap::append_record(contents, record);
  }
  chunk.uncompressed_size = contents.size();
  chunk.uncompressed_crc = mcap::crc32(contents);
  chunk.records = contents;
  write(out, chunk, pad);
  if (!message_index) return;
  for (const auto id : channel_order) write(out, indexes[id], pad);
}

}  // namespace

std::string rebuild_conformance_file(const json& expected) {
  std::set<std::string> features;
  for (const auto& feature : expected["meta"]["variant"]["features"]) features.insert(feature);
  const bool pad = features.count("pad") != 0;
  std::vector<std::string> storage;
  storage.reserve(expected["records"].size());
  std::vector<mcap::Record> records;
  for (const auto& record : expected["records"])
    records.push_back(record_from_json(record, storage));

  std::string out(mcap::kMagic);
  std::size_t i = 0;
  std::vector<mcap::Record> chunked;
  for (; !std::holds_alternative<mcap::DataEnd>(records.at(i)); ++i) {
    const auto& record = records[i];
    const bool chunkable = std::holds_alternative<mcap::Schema>(record) ||
                           std::holds_alternative<mcap::Channel>(record) ||
                           std::holds_alternative<mcap::Message>(record);
    if (features.count("ch") != 0 && chunkable) {
      chunked.push_back(record);
    } else {
      write(out, with_crc(record), pad);
    }
  }
  if (features.count("ch") != 0) write_chunk(out, chunked, features.count("mx") != 0, pad);
  write(out, mcap::DataEnd{mcap::crc32(out)}, pad);
  for (++i; i < records.size(); ++i) write(out, records[i], pad);
  out.append(mcap::kMagic);
  return out;
}

std::optional<LfsPointer> read_lfs_pointer(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind("version https://git-lfs", 0) != 0) return std::nullopt;
  LfsPointer pointer;
  while (std::getline(in, line)) {
    if (line.rfind("oid sha256:", 0) == 0) pointer.sha256 = line.substr(11);
    if (line.rfind("size ", 0) == 0) pointer.size = std::stoull(line.substr(5));
  }
  return pointer;
}

std::vector<std::string> sha256_of_files(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> sums;
  for (std::size_t start = 0; start < paths.size(); start += 100) {
    std::string command = "sha256sum";
    for (std::size_t i = start; i < std::min(paths.size(), start + 100); ++i)
      command += " '" + paths[i].string() + "'";
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) throw std::runtime_error("cannot run sha256sum");
    char line[4096];
    while (std::fgets(line, sizeof(line), pipe) != nullptr) sums.emplace_back(line, 64);
    pclose(pipe);
  }
  return sums;
}

}  // namespace laserslam::testing

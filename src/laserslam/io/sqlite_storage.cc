#include "laserslam/io/sqlite_storage.h"

#include <sqlite3.h>

#include <fstream>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};

struct Statement {
  sqlite3_stmt* statement;
  ~Statement() { sqlite3_finalize(statement); }
};

std::string column_text(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

}  // namespace

SqliteStorage::SqliteStorage(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(path_, 0, "", "no such file");
  std::string head(kSqliteMagic.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (in.gcount() != static_cast<std::streamsize>(head.size()) || head != kSqliteMagic) {
    throw InputError(path_, 0, "", "not an SQLite database (no 'SQLite format 3' header)");
  }
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    fail("cannot open");
  }
  if (!has_table("topics") || !has_table("messages")) {
    throw InputError(path_, 0, "", "not a rosbag2 database (no topics and messages tables)");
  }
  read_topics();
  if (has_table("message_definitions")) read_definitions();
  read_counts();
  messages_ = prepare("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id");
}

SqliteStorage::~SqliteStorage() {
  sqlite3_finalize(messages_);
  sqlite3_close(db_);
}

void SqliteStorage::fail(const std::string& what) const {
  throw InputError(path_, 0, "", what + ": " + (db_ != nullptr ? sqlite3_errmsg(db_) : "?"));
}

sqlite3_stmt* SqliteStorage::prepare(const char* sql) const {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &statement, nullptr) != SQLITE_OK) {
    sqlite3_finalize(statement);
    fail(std::string("cannot read (") + sql + ")");
  }
  return statement;
}

bool SqliteStorage::has_table(const char* name) const {
  const Statement query{prepare("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?")};
  sqlite3_bind_text(query.statement, 1, name, -1, SQLITE_STATIC);
  return sqlite3_step(query.statement) == SQLITE_ROW;
}

void SqliteStorage::read_topics() {
  const Statement query{prepare("SELECT id, name, type, serialization_format FROM topics")};
  int status = SQLITE_ROW;
  while ((status = sqlite3_step(query.statement)) == SQLITE_ROW) {
    Ros2Topic topic;
    topic.name = column_text(query.statement, 1);
    topic.type = column_text(query.statement, 2);
    topic.serialization = column_text(query.statement, 3);
    topic.messages = 0;
    topic_of_id_[sqlite3_column_int64(query.statement, 0)] = topics_.size();
    topics_.push_back(std::move(topic));
  }
  if (status != SQLITE_DONE) fail("cannot read the topics table");
}

void SqliteStorage::read_definitions() {
  const Statement query{
      prepare("SELECT topic_type, encoding, encoded_message_definition FROM message_definitions")};
  while (sqlite3_step(query.statement) == SQLITE_ROW) {
    const std::string type = column_text(query.statement, 0);
    for (Ros2Topic& topic : topics_) {
      if (topic.type != type) continue;
      topic.schema_encoding = column_text(query.statement, 1);
      topic.schema = column_text(query.statement, 2);
    }
  }
}

void SqliteStorage::read_counts() {
  const Statement query{prepare(
      "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages GROUP BY topic_id")};
  std::uint64_t first = UINT64_MAX;
  std::uint64_t last = 0;
  while (sqlite3_step(query.statement) == SQLITE_ROW) {
    const auto topic = topic_of_id_.find(sqlite3_column_int64(query.statement, 0));
    const auto count = static_cast<std::uint64_t>(sqlite3_column_int64(query.statement, 1));
    total_messages_ += count;
    if (topic != topic_of_id_.end()) topics_[topic->second].messages = count;
    first = std::min(first, static_cast<std::uint64_t>(sqlite3_column_int64(query.statement, 2)));
    last = std::max(last, static_cast<std::uint64_t>(sqlite3_column_int64(query.statement, 3)));
  }
  if (total_messages_ > 0) time_range_ = {first, last};
}

std::optional<Ros2Message> SqliteStorage::next() {
  while (true) {
    const int status = sqlite3_step(messages_);
    if (status == SQLITE_DONE) return std::nullopt;
    if (status != SQLITE_ROW) fail("cannot read the messages table");
    ++read_;
    const auto topic = topic_of_id_.find(sqlite3_column_int64(messages_, 0));
    if (topic == topic_of_id_.end()) {
      throw InputError(path_, 0, "messages row " + std::to_string(read_),
                       "topic_id " + std::to_string(sqlite3_column_int64(messages_, 0)) +
                           " is not in the topics table");
    }
    const auto* blob = static_cast<const char*>(sqlite3_column_blob(messages_, 2));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(messages_, 2));
    return Ros2Message{topic->second,
                       static_cast<std::uint64_t>(sqlite3_column_int64(messages_, 1)),
                       std::string_view(blob == nullptr ? "" : blob, size)};
  }
}

double SqliteStorage::fraction_consumed() const {
  if (total_messages_ == 0) return 1.0;
  return static_cast<double>(read_) / static_cast<double>(total_messages_);
}

}  // namespace laserslam

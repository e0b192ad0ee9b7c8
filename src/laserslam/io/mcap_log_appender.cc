#include "laserslam/io/mcap_log_appender.h"

#include <cerrno>
#include <cstring>

#include "laserslam/common/error.h"
#include "laserslam/common/stopwatch.h"
#include "laserslam/io/carmen_log_appender.h"

namespace laserslam {
namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw OutputError(path.string(), std::strerror(errno));
  return file;
}

}  // namespace

McapLogAppender::McapLogAppender(std::filesystem::path path, double flush_interval_s,
                                 const std::string& /*comment*/)
    : path_(std::move(path)),
      flush_interval_s_(flush_interval_s),
      file_(open_for_writing(path_)),
      writer_(file_),
      ros_(writer_),
      last_flush_s_(steady_seconds()) {
  writer_.flush();  // the header is on disk: a valid (empty) log from the start
}

McapLogAppender::~McapLogAppender() {
  try {
    close();
  } catch (const OutputError&) {
    // Reported by an explicit close(); a destructor must not throw.
  }
}

void McapLogAppender::append(const Measurement& measurement) {
  ros_.write(measurement);
  if (steady_seconds() - last_flush_s_ >= flush_interval_s_) flush();
}

void McapLogAppender::flush() {
  if (closed_) return;
  writer_.flush();
  last_flush_s_ = steady_seconds();
  if (!file_) throw OutputError(path_.string(), "write failed");
}

void McapLogAppender::close() {
  if (closed_) return;
  closed_ = true;
  writer_.finish();
  file_.flush();
  file_.close();
  if (!file_) throw OutputError(path_.string(), "write failed");
}

bool is_recording_path(const std::filesystem::path& path) {
  const auto extension = path.extension();
  return extension == ".clf" || extension == ".log" || extension == ".mcap";
}

std::unique_ptr<LogAppender> open_log_appender(const std::filesystem::path& path,
                                               double flush_interval_s,
                                               const std::string& comment) {
  if (path.extension() == ".mcap") {
    return std::make_unique<McapLogAppender>(path, flush_interval_s, comment);
  }
  auto log = std::make_unique<CarmenLogAppender>(path, flush_interval_s);
  if (!comment.empty()) log->comment(comment);
  return log;
}

}  // namespace laserslam

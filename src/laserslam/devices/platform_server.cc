#include "laserslam/devices/platform_server.h"

#include "laserslam/devices/device_error.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {
namespace {

constexpr double kWriteTimeoutS = 1.0;

std::span<const std::uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

}  // namespace

PlatformServer::PlatformServer(int port, PlatformHello hello)
    : listener_(port), hello_(hello), thread_([this] { serve(); }) {}

PlatformServer::~PlatformServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::optional<VelocityCommand> PlatformServer::take_command() {
  std::lock_guard lock(mutex_);
  if (commands_.empty()) return std::nullopt;
  const VelocityCommand command = commands_.front();
  commands_.pop_front();
  return command;
}

std::size_t PlatformServer::commands_waiting() const {
  std::lock_guard lock(mutex_);
  return commands_.size();
}

bool PlatformServer::connected() const {
  std::lock_guard lock(mutex_);
  return client_ != nullptr;
}

PlatformServerStatistics PlatformServer::statistics() const {
  std::lock_guard lock(mutex_);
  return statistics_;
}

void PlatformServer::send(const std::vector<PlatformMessage>& messages) {
  std::string line;
  for (const PlatformMessage& message : messages) line += encode_platform_message(message);
  std::lock_guard lock(mutex_);
  if (!client_) return;
  try {
    client_->write_all(bytes_of(line), kWriteTimeoutS);
  } catch (const DeviceError&) {
    // The navigator is gone; the reading side notices and waits for the next one.
  }
}

void PlatformServer::serve() {
  while (!stop_) {
    std::unique_ptr<FdStream> client = listener_.accept(0.05);
    if (!client) continue;
    // The session reads through the same descriptor that send() writes to.
    FdStream& link = *client;
    {
      std::lock_guard lock(mutex_);
      client_ = std::move(client);
      commands_.clear();  // a new navigator starts afresh
      ++statistics_.sessions;
    }
    send({hello_});
    session(link);
    std::lock_guard lock(mutex_);
    client_.reset();
    commands_.clear();
  }
}

void PlatformServer::session(FdStream& client) {
  TelegramReader reader(client, find_platform_line);
  try {
    while (!stop_) {
      const auto line = reader.next(0.05);
      if (!line) continue;
      const std::string_view text(reinterpret_cast<const char*>(line->data()), line->size() - 1);
      std::optional<VelocityCommand> command;
      std::string problem;
      try {
        const PlatformMessage message = parse_platform_message(text);
        if (const auto* velocity = std::get_if<VelocityCommand>(&message)) {
          command = *velocity;
        } else {
          problem = "only VEL is accepted here";
        }
      } catch (const ProtocolError& error) {
        problem = error.what();
      }
      if (command) {
        std::lock_guard lock(mutex_);
        commands_.push_back(*command);
        ++statistics_.commands;
      } else {
        {
          std::lock_guard lock(mutex_);
          ++statistics_.bad_lines;
        }
        send({PlatformError{problem}});
      }
    }
  } catch (const DeviceError&) {
    // The navigator closed the link.
  }
}

}  // namespace laserslam

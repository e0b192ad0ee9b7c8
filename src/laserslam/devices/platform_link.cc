#include "laserslam/devices/platform_link.h"

#include "laserslam/common/error.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {
namespace {

struct HostPort {
  std::string host;
  int port = 0;
};

HostPort parse_tcp_uri(const std::string& uri) {
  constexpr std::string_view kScheme = "tcp://";
  const auto colon = uri.rfind(':');
  if (uri.rfind(kScheme, 0) != 0 || colon == std::string::npos || colon < kScheme.size()) {
    throw ConfigError("--platform", "'" + uri + "' is not tcp://HOST:PORT");
  }
  HostPort result{uri.substr(kScheme.size(), colon - kScheme.size()), 0};
  try {
    std::size_t used = 0;
    result.port = std::stoi(uri.substr(colon + 1), &used);
    if (used != uri.size() - colon - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw ConfigError("--platform", "'" + uri + "': the port is not a number");
  }
  if (result.host.empty() || result.port <= 0 || result.port > 65535) {
    throw ConfigError("--platform", "'" + uri + "' is not tcp://HOST:PORT");
  }
  return result;
}

}  // namespace

PlatformLink::PlatformLink(const std::string& uri, double timeout_s) : uri_(uri) {
  const HostPort address = parse_tcp_uri(uri);
  stream_ = connect_tcp(address.host, address.port, timeout_s);
  reader_ = std::make_unique<TelegramReader>(*stream_, find_platform_line);
  const auto greeting = next(timeout_s);
  if (!greeting)
    throw DeviceError(uri_ + ": no greeting within " + std::to_string(timeout_s) + " s");
  const auto* hello = std::get_if<PlatformHello>(&*greeting);
  if (hello == nullptr) throw ProtocolError(uri_ + ": the first line is not HELLO");
  hello_ = *hello;
}

void PlatformLink::send(const VelocityCommand& command) {
  const std::string line = encode_platform_message(command);
  stream_->write_all({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()}, 1.0);
}

std::optional<PlatformMessage> PlatformLink::next(double timeout_s) {
  const auto line = reader_->next(timeout_s);
  if (!line) return std::nullopt;
  const std::string_view text(reinterpret_cast<const char*>(line->data()), line->size() - 1);
  try {
    return parse_platform_message(text);
  } catch (const ProtocolError& error) {
    throw ProtocolError(uri_ + ": " + error.what());
  }
}

}  // namespace laserslam

#pragma once

#include <memory>
#include <optional>
#include <string>

#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/platform_protocol.h"

namespace laserslam {

// The navigator's side of the platform channel (platform_protocol.h): connects to
// tcp://HOST:PORT, reads the greeting, sends velocity commands and hands out the platform's
// lines (ODOM, TRUTH, ERR) as they come. Throws DeviceError when the link fails, ProtocolError
// for a line that breaks the protocol.
class PlatformLink {
 public:
  // `uri`: tcp://HOST:PORT. Throws ConfigError for another form.
  PlatformLink(const std::string& uri, double timeout_s);

  const PlatformHello& hello() const { return hello_; }
  const std::string& uri() const { return uri_; }
  void send(const VelocityCommand& command);
  // The next line from the platform, or nullopt when none came within timeout_s.
  std::optional<PlatformMessage> next(double timeout_s);

 private:
  std::string uri_;
  std::unique_ptr<FdStream> stream_;
  std::unique_ptr<TelegramReader> reader_;
  PlatformHello hello_;
};

}  // namespace laserslam

#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/platform_protocol.h"

namespace laserslam {

struct PlatformServerStatistics {
  std::size_t sessions = 0;
  std::size_t commands = 0;
  std::size_t bad_lines = 0;  // answered with ERR
};

// The motor controller's side of the platform channel (platform_protocol.h), as the emulator
// plays it: accepts one navigator at a time on a TCP port, greets it, queues the velocity
// commands it sends (a line it cannot read gets ERR) and sends it the odometry. A thread of its
// own accepts and reads; send() and take_command() may be called from any other thread.
class PlatformServer {
 public:
  PlatformServer(int port, PlatformHello hello);
  ~PlatformServer();
  PlatformServer(const PlatformServer&) = delete;
  PlatformServer& operator=(const PlatformServer&) = delete;

  int port() const { return listener_.port(); }
  const PlatformHello& hello() const { return hello_; }
  // The oldest command not yet taken.
  std::optional<VelocityCommand> take_command();
  std::size_t commands_waiting() const;
  bool connected() const;
  // To the navigator connected now (dropped when there is none, or its link failed); several
  // messages go out in one write.
  void send(const std::vector<PlatformMessage>& messages);
  PlatformServerStatistics statistics() const;

 private:
  void serve();
  void session(FdStream& client);

  TcpListener listener_;
  PlatformHello hello_;
  mutable std::mutex mutex_;
  std::deque<VelocityCommand> commands_;
  std::unique_ptr<FdStream> client_;  // guarded by mutex_ (written by send())
  PlatformServerStatistics statistics_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace laserslam

#pragma once

#include <atomic>
#include <map>
#include <string>

#include "laserslam/devices/laser_device.h"

namespace laserslam::cli {

// SIGINT and SIGTERM set the returned flag instead of killing the process, so that a live run
// closes its files and finishes its outputs; a second signal a second or more after the first
// kills as usual (one sooner is the same request twice: timeout(1) sends it so).
const std::atomic<bool>& install_stop_signals();

// The live commands' terminal: a status line redrawn on a TTY (quiet when piped) and the
// device's events on stderr as one-line messages; a warning that repeats (the same text but
// for its numbers) is printed at most once a second, with the count of those left out.
class LiveConsole {
 public:
  explicit LiveConsole(bool progress);
  ~LiveConsole();
  LiveConsole(const LiveConsole&) = delete;
  LiveConsole& operator=(const LiveConsole&) = delete;

  void status(const std::string& text);
  // Whether status() would draw now (a TTY, and the last line is old enough): what the line
  // says need only be worked out then.
  bool status_due() const;
  void event(const DeviceEvent& event);
  void finish();

 private:
  void clear_line();

  bool progress_;
  bool drawn_ = false;
  double last_status_s_ = -1.0;
  struct Repeats {
    double last_s = -1.0;
    std::size_t suppressed = 0;
  };
  std::map<std::string, Repeats> warnings_;  // by the message with its numbers left out
};

}  // namespace laserslam::cli

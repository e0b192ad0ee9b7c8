#include "live.h"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>

#include "cli.h"

namespace laserslam::cli {
namespace {

// The process-wide state a signal handler needs: whether a stop was asked for, and when.
std::atomic<bool> stop_requested{false};
std::atomic<std::int64_t> first_signal_ns{0};

// A repeat within this of the first signal is the same request sent twice: timeout(1) signals
// its command and then the command's process group, which holds the command too.
constexpr std::int64_t kRepeatWindowNs = 1'000'000'000;

std::int64_t monotonic_ns() {  // clock_gettime is async-signal-safe
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

void on_stop_signal(int signal_number) {
  const std::int64_t now_ns = monotonic_ns();
  if (!stop_requested.exchange(true)) {
    first_signal_ns = now_ns;
    return;
  }
  if (now_ns - first_signal_ns < kRepeatWindowNs) return;
  std::signal(signal_number, SIG_DFL);  // a second request ends the process
  std::raise(signal_number);
}

}  // namespace

const std::atomic<bool>& install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);
  return stop_requested;
}

LiveConsole::LiveConsole(bool progress) : progress_(progress && isatty(STDERR_FILENO) != 0) {}

LiveConsole::~LiveConsole() { finish(); }

void LiveConsole::clear_line() {
  if (drawn_) std::fputs("\r\033[K", stderr);
  drawn_ = false;
}

bool LiveConsole::status_due() const {
  return progress_ && (last_status_s_ < 0.0 || steady_seconds() - last_status_s_ >= 0.2);
}

void LiveConsole::status(const std::string& text) {
  if (!status_due()) return;
  last_status_s_ = steady_seconds();
  clear_line();
  std::fputs(("\r" + text).c_str(), stderr);
  drawn_ = true;
}

void LiveConsole::event(const DeviceEvent& event) {
  std::size_t suppressed = 0;
  if (event.kind == DeviceEvent::Kind::kWarning) {
    std::string key;
    for (const char c : event.message) {
      if (c < '0' || c > '9') key += c;
    }
    Repeats& repeats = warnings_[key];
    const double now = steady_seconds();
    if (repeats.last_s >= 0.0 && now - repeats.last_s < 1.0) {
      ++repeats.suppressed;
      return;
    }
    repeats.last_s = now;
    suppressed = repeats.suppressed;
    repeats.suppressed = 0;
  }
  clear_line();
  const char* level = event.kind == DeviceEvent::Kind::kConnected ? "note" : "warning";
  if (event.kind == DeviceEvent::Kind::kGaveUp) level = "error";
  std::fprintf(stderr, "laserslam: %s: %s", level, event.message.c_str());
  if (suppressed > 0) std::fprintf(stderr, " (and %zu like it before)", suppressed);
  std::fputs("\n", stderr);
}

void LiveConsole::finish() {
  if (drawn_) std::fputs("\n", stderr);
  drawn_ = false;
}

}  // namespace laserslam::cli

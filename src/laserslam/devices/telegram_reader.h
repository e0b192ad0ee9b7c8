#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "laserslam/common/stopwatch.h"
#include "laserslam/devices/byte_stream.h"

namespace laserslam {

// What a protocol's frame finder says about the start of a byte buffer. Every protocol has one
// (find_cola_b_frame, find_cola_a_frame, find_lms200_frame, find_scip_message): a pure function
// of the bytes, so that a fuzz target can call it on anything.
struct FrameMatch {
  enum class Status {
    kFrame,       // a whole, checked frame: bytes [skipped, skipped + length)
    kIncomplete,  // a frame may start at `skipped` but has not fully arrived
    kCorrupt,     // bytes [skipped, skipped + length) looked like a frame but failed its check
  };
  Status status = Status::kIncomplete;
  std::size_t skipped = 0;  // leading bytes that belong to no frame (garbage)
  std::size_t length = 0;
  std::string error;  // why a corrupt frame was rejected
};

using FrameFinder = std::function<FrameMatch(std::span<const std::uint8_t>)>;

// Counters of what a reader threw away, for metrics and messages.
struct TelegramStatistics {
  std::size_t frames = 0;
  std::size_t garbage_bytes = 0;
  std::size_t corrupt_frames = 0;
};

// Cuts a byte stream into frames with a FrameFinder: skips garbage between frames, drops
// corrupt ones (reported through `on_problem`, never printed), keeps partial ones for later.
class TelegramReader {
 public:
  using ProblemCallback = std::function<void(const std::string&)>;

  TelegramReader(ByteStream& stream, FrameFinder finder, std::size_t max_frame_bytes = 1 << 20);

  // The next whole frame (all its bytes, header and checksum included), or nullopt when none
  // completed within timeout_s. Throws DeviceError when the link fails.
  std::optional<std::vector<std::uint8_t>> next(double timeout_s);
  // A frame already buffered, without reading.
  std::optional<std::vector<std::uint8_t>> buffered();
  void set_problem_callback(ProblemCallback callback) { on_problem_ = std::move(callback); }
  const TelegramStatistics& statistics() const { return statistics_; }
  // Host time (steady clock, s) at which the last returned frame's last byte was read.
  double last_frame_time_s() const { return last_frame_time_s_; }
  void clear() { buffer_.clear(); }

 private:
  ByteStream* stream_;
  FrameFinder finder_;
  std::size_t max_frame_bytes_;
  std::vector<std::uint8_t> buffer_;
  TelegramStatistics statistics_;
  ProblemCallback on_problem_;
  double last_read_time_s_ = 0.0;
  double last_frame_time_s_ = 0.0;
};

// Seconds since the UNIX epoch (the host clock scans are stamped with).
double host_seconds();

}  // namespace laserslam

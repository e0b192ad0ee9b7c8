#include "laserslam/devices/telegram_reader.h"

#include <algorithm>
#include <array>
#include <chrono>

#include "laserslam/devices/device_error.h"

namespace laserslam {

double host_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

TelegramReader::TelegramReader(ByteStream& stream, FrameFinder finder, std::size_t max_frame_bytes)
    : stream_(&stream), finder_(std::move(finder)), max_frame_bytes_(max_frame_bytes) {}

std::optional<std::vector<std::uint8_t>> TelegramReader::buffered() {
  for (;;) {
    const FrameMatch match = finder_(buffer_);
    const auto erase = [this](std::size_t count) {
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(count));
    };
    if (match.skipped > 0) {
      statistics_.garbage_bytes += match.skipped;
      if (on_problem_) {
        on_problem_("skipped " + std::to_string(match.skipped) + " bytes between telegrams");
      }
    }
    switch (match.status) {
      case FrameMatch::Status::kFrame: {
        std::vector<std::uint8_t> frame(
            buffer_.begin() + static_cast<std::ptrdiff_t>(match.skipped),
            buffer_.begin() + static_cast<std::ptrdiff_t>(match.skipped + match.length));
        erase(match.skipped + match.length);
        ++statistics_.frames;
        last_frame_time_s_ = last_read_time_s_;
        return frame;
      }
      case FrameMatch::Status::kCorrupt:
        ++statistics_.corrupt_frames;
        if (on_problem_) on_problem_("dropped a telegram: " + match.error);
        erase(match.skipped + std::max<std::size_t>(match.length, 1));
        continue;
      case FrameMatch::Status::kIncomplete:
        erase(match.skipped);
        if (buffer_.size() > max_frame_bytes_) {
          // A "frame" longer than any the protocol has: resynchronise one byte further on.
          ++statistics_.corrupt_frames;
          if (on_problem_) on_problem_("dropped an over-long telegram");
          erase(1);
          continue;
        }
        return std::nullopt;
    }
  }
}

std::optional<std::vector<std::uint8_t>> TelegramReader::next(double timeout_s) {
  const double deadline = steady_seconds() + timeout_s;
  std::array<std::uint8_t, 4096> chunk{};
  for (;;) {
    if (auto frame = buffered()) return frame;
    const double left = deadline - steady_seconds();
    if (left <= 0.0) return std::nullopt;
    const std::size_t count = stream_->read_some(chunk, left);
    if (count == 0) return std::nullopt;
    last_read_time_s_ = steady_seconds();
    buffer_.insert(buffer_.end(), chunk.begin(),
                   chunk.begin() + static_cast<std::ptrdiff_t>(count));
  }
}

}  // namespace laserslam

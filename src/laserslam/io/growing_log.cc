#include "laserslam/io/growing_log.h"

#include <chrono>
#include <filesystem>
#include <thread>

namespace laserslam {

GrowingLog::GrowingLog(std::string path, double poll_interval_s)
    : path_(std::move(path)), poll_interval_s_(poll_interval_s) {}

std::optional<Measurement> GrowingLog::next(double timeout_s, const std::atomic<bool>* stop) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (!reader_ && std::filesystem::is_regular_file(path_)) {
      reader_ = std::make_unique<CarmenReader>(path_, CarmenReaderOptions{}, true);
    }
    if (reader_) {
      if (auto measurement = reader_->next()) return measurement;
    }
    if (Clock::now() >= deadline || (stop != nullptr && *stop)) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_interval_s_));
  }
}

}  // namespace laserslam

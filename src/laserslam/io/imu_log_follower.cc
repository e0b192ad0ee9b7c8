#include "laserslam/io/imu_log_follower.h"

#include <algorithm>
#include <chrono>

namespace laserslam {

bool ImuLogFollower::read_one(double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    auto measurement = log_->next(std::max(left, 0.0));
    if (!measurement) return false;
    if (const auto* sample = std::get_if<ImuSample>(&*measurement)) {
      waiting_.push_back(*sample);
      ++samples_read_;
      end_s_ = std::max(end_s_, sample->timestamp_s);
      return true;
    }
  }
}

std::vector<ImuSample> ImuLogFollower::take_until(double t) {
  while (end_s_ <= t && read_one(0.0)) {
  }
  std::vector<ImuSample> due;
  while (!waiting_.empty() && waiting_.front().timestamp_s <= t) {
    due.push_back(waiting_.front());
    waiting_.pop_front();
  }
  return due;
}

ImuLogFollower::Rest ImuLogFollower::take_rest(double t, double wait_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (end_s_ < t) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0 || !read_one(left)) break;
  }
  while (read_one(0.0)) {
  }
  Rest rest{{waiting_.begin(), waiting_.end()}, end_s_ >= t};
  waiting_.clear();
  return rest;
}

}  // namespace laserslam

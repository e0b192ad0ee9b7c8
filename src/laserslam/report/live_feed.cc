#include "laserslam/report/live_feed.h"

namespace laserslam {

LiveFeed::LiveFeed(double min_period_s)
    : min_period_s_(min_period_s),
      last_offer_(std::chrono::steady_clock::now() -
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(min_period_s))) {}

void LiveFeed::record_pose(const StampedPose2& pose) { recorded_.push_back(pose); }

bool LiveFeed::due() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_offer_).count() >=
         min_period_s_;
}

void LiveFeed::hand_over(LiveFrame frame) {
  std::vector<StampedPose2> poses;
  if (frame.replaces_poses) {
    poses = std::move(frame.poses);  // the whole trajectory: the recorded poses are in it
  } else {
    if (pending_) {  // the server has not taken them yet
      poses = std::move(pending_->poses);
      frame.replaces_poses = pending_->replaces_poses;
    }
    poses.insert(poses.end(), recorded_.begin(), recorded_.end());
    poses.insert(poses.end(), frame.poses.begin(), frame.poses.end());
  }
  if (pending_ && frame.loop_closures.empty()) {
    frame.loop_closures = std::move(pending_->loop_closures);
  }
  recorded_.clear();
  frame.poses = std::move(poses);
  pending_ = std::move(frame);
}

bool LiveFeed::offer(LiveFrame frame) {
  last_offer_ = std::chrono::steady_clock::now();
  ++offered_;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;  // the server is taking a frame: try again next time
  hand_over(std::move(frame));
  lock.unlock();
  ready_.notify_all();
  return true;
}

void LiveFeed::finish(LiveFrame frame) {
  frame.final = true;
  {
    const std::lock_guard lock(mutex_);
    hand_over(std::move(frame));
    finished_ = true;
  }
  ready_.notify_all();
}

std::optional<LiveFrame> LiveFeed::wait_frame(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return pending_.has_value(); });
  if (!pending_) return std::nullopt;
  LiveFrame frame = std::move(*pending_);
  pending_.reset();
  return frame;
}

bool LiveFeed::finished() const {
  const std::lock_guard lock(mutex_);
  return finished_ && !pending_;
}

}  // namespace laserslam

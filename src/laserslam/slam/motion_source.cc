#include "laserslam/slam/motion_source.h"

#include <algorithm>

namespace laserslam {

void ConstantVelocity::reanchor(const Pose2& pose) {
  if (!last_) return;
  const Pose2 correction = pose * last_->pose.inverse();
  last_->pose = pose;
  if (before_) before_->pose = correction * before_->pose;
}

Pose2 ConstantVelocity::step(double timestamp_s) const {
  if (!last_ || !before_) return Pose2();
  const Pose2 step = Pose2::between(before_->pose, last_->pose);
  const double previous_dt = last_->timestamp_s - before_->timestamp_s;
  const double dt = timestamp_s - last_->timestamp_s;
  if (!(previous_dt > 1e-6 && dt > 0.0)) return step;
  const double ratio = std::min(dt / previous_dt, 3.0);
  return {step.x() * ratio, step.y() * ratio, step.theta() * ratio};
}

}  // namespace laserslam

#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "laserslam/geometry/pose2.h"
#include "laserslam/geometry/trajectory.h"

namespace laserslam {

// Where the motion between scans comes from.
enum class MotionSource {
  kOdometry,  // wheel (or any) odometry poses given with each scan
  kNone,      // none: a constant-velocity guess refined by matching each scan (helmet, handheld)
};
inline std::array<std::pair<MotionSource, std::string_view>, 2> enum_names(MotionSource) {
  return {{{MotionSource::kOdometry, "odometry"}, {MotionSource::kNone, "none"}}};
}

// The motion prior without odometry: the last motion repeated, scaled to this scan's time step
// when the clock is usable (at most threefold, so that a gap in the log does not fling the
// guess away).
class ConstantVelocity {
 public:
  // The pose the next prediction continues from (a tracked or matched pose) and its time.
  void observe(const StampedPose2& pose) {
    before_ = last_;
    last_ = pose;
  }
  // The last observed pose is now `pose` (the frame it was in was re-anchored); the pose before
  // moves with it, which keeps the velocity.
  void reanchor(const Pose2& pose);
  // The motion from the last observed pose to the scan at `timestamp_s`, in its frame.
  Pose2 step(double timestamp_s) const;
  const std::optional<StampedPose2>& last() const { return last_; }

 private:
  std::optional<StampedPose2> last_;
  std::optional<StampedPose2> before_;
};

}  // namespace laserslam

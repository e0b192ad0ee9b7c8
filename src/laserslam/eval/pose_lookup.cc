#include "laserslam/eval/pose_lookup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/validate.h"

namespace laserslam {

void PoseLookupOptions::validate() const {
  require_non_negative(timestamp_tolerance_s, "timestamp_tolerance_s");
  require(timestamp_tolerance_s < 1.0, "timestamp_tolerance_s",
          "must be < 1 s (it matches poses by their stamps)");
  require_positive(max_interpolation_gap_s, "max_interpolation_gap_s");
}

PoseIndex::PoseIndex(Trajectory trajectory) : poses_(std::move(trajectory)) {
  std::stable_sort(poses_.begin(), poses_.end(), [](const StampedPose2& a, const StampedPose2& b) {
    return a.timestamp_s < b.timestamp_s;
  });
}

PoseLookup PoseIndex::find(double timestamp_s, const PoseLookupOptions& options) const {
  PoseLookup lookup;
  if (poses_.empty()) {
    lookup.nearest_gap_s = std::numeric_limits<double>::infinity();
    return lookup;
  }
  const auto after =
      std::lower_bound(poses_.begin(), poses_.end(), timestamp_s,
                       [](const StampedPose2& pose, double t) { return pose.timestamp_s < t; });
  // The nearest pose is `after` or the one before it; on a tie the earlier one wins.
  auto nearest = after;
  if (after == poses_.end() || (after != poses_.begin() && timestamp_s - (after - 1)->timestamp_s <=
                                                               after->timestamp_s - timestamp_s)) {
    nearest = after - 1;
  }
  lookup.nearest_gap_s = std::abs(nearest->timestamp_s - timestamp_s);
  if (lookup.nearest_gap_s <= options.timestamp_tolerance_s) {
    lookup.pose = nearest->pose;
    return lookup;
  }
  if (options.interpolate && after != poses_.begin() && after != poses_.end()) {
    const auto before = after - 1;
    const double span = after->timestamp_s - before->timestamp_s;
    if (span > 0.0 && span <= options.max_interpolation_gap_s) {
      lookup.pose =
          interpolate(before->pose, after->pose, (timestamp_s - before->timestamp_s) / span);
      lookup.interpolated = true;
    }
  }
  return lookup;
}

}  // namespace laserslam

#pragma once

#include <cstddef>
#include <optional>

#include "laserslam/geometry/trajectory.h"

namespace laserslam {

// How a timestamp of a relations file or a reference trajectory finds its pose in an estimated
// trajectory.
struct PoseLookupOptions {
  // A pose matches when its stamp is within this many seconds of the one asked for (the nearest
  // one wins). The benchmark's relations are printed to 1e-6 s, CARMEN ipc stamps too.
  double timestamp_tolerance_s = 1e-4;
  // Off by default: the benchmark scores the poses the estimator put out, not interpolations.
  // On: a stamp with no matching pose takes the pose interpolated between its two neighbours
  // (linear in x, y, shortest arc in heading), when they are at most max_interpolation_gap_s
  // apart.
  bool interpolate = false;
  double max_interpolation_gap_s = 0.5;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("timestamp_tolerance_s", timestamp_tolerance_s);
    v("interpolate", interpolate);
    v("max_interpolation_gap_s", max_interpolation_gap_s);
  }
  void validate() const;
};

struct PoseLookup {
  std::optional<Pose2> pose;
  bool interpolated = false;
  // Distance in time to the nearest pose of the trajectory (for error messages).
  double nearest_gap_s = 0.0;
};

// A trajectory sorted by time for lookups by timestamp. Input order does not matter (some logs'
// clocks step back); poses with equal stamps keep their input order.
class PoseIndex {
 public:
  explicit PoseIndex(Trajectory trajectory);

  PoseLookup find(double timestamp_s, const PoseLookupOptions& options) const;

  const Trajectory& poses() const { return poses_; }
  std::size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }

 private:
  Trajectory poses_;
};

}  // namespace laserslam

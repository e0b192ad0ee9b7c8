#pragma once

#include <cstddef>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// When a scan updates the filter (GMapping processes a scan only after the robot moved
// linearUpdate or turned angularUpdate, or temporalUpdate seconds passed). Any enabled
// criterion triggers; the first scan always updates.
//
// The defaults are GMapping's (ROS gmapping's 1.0 m / 0.5 rad). On the real logs they are as
// accurate as 0.5 m / 0.25 rad (slightly better: CSAIL 0.0375 vs 0.0376 m, ACES 0.0487 vs
// 0.0537, Intel 0.0229 vs 0.0231 after the back end) at half the updates, so about half the
// filter's time (docs/slam.md).
struct UpdatePolicyOptions {
  double linear_update_m = 1.0;     // linearUpdate
  double angular_update_rad = 0.5;  // angularUpdate
  double temporal_update_s = 0.0;   // temporalUpdate; <= 0 disables (GMapping: -1)
  std::size_t every_nth_scan = 0;   // no GMapping equivalent; 0 disables, 1 updates every scan

  template <typename Visitor>
  void visit(Visitor& v) {
    v("linear_update_m", linear_update_m);
    v("angular_update_rad", angular_update_rad);
    v("temporal_update_s", temporal_update_s);
    v("every_nth_scan", every_nth_scan);
  }
  void validate() const;
};

class UpdatePolicy {
 public:
  explicit UpdatePolicy(const UpdatePolicyOptions& options = {});

  // Called once per scan with the motion since the previous scan and the scan's time; true when
  // this scan should update. Motion is summed as GMapping does (path length and total turn),
  // time only over steps forward (logs whose clock steps back are handled).
  bool should_update(const Pose2& motion_since_previous_scan, double timestamp_s);

 private:
  UpdatePolicyOptions options_;
  bool first_ = true;
  double linear_m_ = 0.0;
  double angular_rad_ = 0.0;
  double elapsed_s_ = 0.0;
  double previous_timestamp_s_ = 0.0;
  std::size_t scans_ = 0;
};

}  // namespace laserslam

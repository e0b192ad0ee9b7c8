#pragma once

#include <cstddef>
#include <optional>

#include "laserslam/sensors/imu_sample.h"

namespace laserslam {

struct StepDetectorOptions {
  double gravity_mps2 = 9.81;
  // Walking: the vertical acceleration (world frame, gravity removed) left ±threshold within the
  // last `window_s`. Standing, even with head motion, keeps it well inside.
  double walking_threshold_mps2 = 1.0;
  double window_s = 0.6;
  // Steps: peaks of vertical acceleration above `step_peak_mps2`, at least `min_step_interval_s`
  // apart (people walk at 1.5–2.5 steps/s).
  double step_peak_mps2 = 1.0;
  double min_step_interval_s = 0.3;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("gravity_mps2", gravity_mps2);
    v("walking_threshold_mps2", walking_threshold_mps2);
    v("window_s", window_s);
    v("step_peak_mps2", step_peak_mps2);
    v("min_step_interval_s", min_step_interval_s);
  }
  void validate() const;
};

// A detected step: its time (the acceleration peak) and the vertical acceleration range over
// the step, which the Weinberg model turns into a length.
struct Step {
  double timestamp_s = 0.0;
  double acceleration_range_mps2 = 0.0;  // max - min of vertical acceleration over the step
};

// Walking/standing and step events from the IMU: the specific force is rotated into the world
// frame with the IMU orientation and gravity is removed, so head tilt does not leak gravity into
// the vertical signal.
class StepDetector {
 public:
  explicit StepDetector(const StepDetectorOptions& options);

  // Feed samples in time order (they need an orientation). Returns a step when one completes.
  std::optional<Step> update(const ImuSample& sample);

  bool walking() const { return walking_; }
  double vertical_acceleration_mps2() const { return vertical_; }
  std::size_t steps() const { return steps_; }

 private:
  StepDetectorOptions options_;
  bool walking_ = false;
  double vertical_ = 0.0;
  double last_excursion_s_ = -1e300;
  // Peak tracking for steps.
  double previous_vertical_ = 0.0;
  bool rising_ = false;
  double last_step_s_ = -1e300;
  double minimum_since_step_ = 0.0;
  double maximum_since_step_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace laserslam

#include "laserslam/perception/step_detector.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void StepDetectorOptions::validate() const {
  require_positive(gravity_mps2, "gravity_mps2");
  require_positive(walking_threshold_mps2, "walking_threshold_mps2");
  require_positive(window_s, "window_s");
  require_positive(step_peak_mps2, "step_peak_mps2");
  require_positive(min_step_interval_s, "min_step_interval_s");
}

StepDetector::StepDetector(const StepDetectorOptions& options)
    : options_((options.validate(), options)) {}

std::optional<Step> StepDetector::update(const ImuSample& sample) {
  const Eigen::Quaterniond orientation =
      sample.orientation.value_or(Eigen::Quaterniond::Identity());
  const double t = sample.timestamp_s;
  vertical_ = (orientation * sample.linear_acceleration_mps2).z() - options_.gravity_mps2;
  if (std::abs(vertical_) > options_.walking_threshold_mps2) last_excursion_s_ = t;
  walking_ = t - last_excursion_s_ <= options_.window_s;

  minimum_since_step_ = std::min(minimum_since_step_, vertical_);
  maximum_since_step_ = std::max(maximum_since_step_, vertical_);
  // A peak: the signal stops rising while above the step threshold.
  std::optional<Step> step;
  const bool now_rising = vertical_ > previous_vertical_;
  if (rising_ && !now_rising && previous_vertical_ > options_.step_peak_mps2 &&
      t - last_step_s_ >= options_.min_step_interval_s) {
    step = Step{t, maximum_since_step_ - minimum_since_step_};
    last_step_s_ = t;
    ++steps_;
    minimum_since_step_ = maximum_since_step_ = vertical_;
  }
  rising_ = now_rising;
  previous_vertical_ = vertical_;
  return step;
}

}  // namespace laserslam

#include "laserslam/perception/step_odometry.h"

#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {

void StepOdometryOptions::validate() const {
  require_non_negative(walking_speed_mps, "walking_speed_mps");
  require(walking_speed_mps <= 10.0, "walking_speed_mps", "must be at most 10 m/s for walking");
  require_positive(weinberg_k, "weinberg_k");
  require_in_range(first_step_fraction, 0.0, 1.0, "first_step_fraction");
  validate_nested(detector, "detector");
}

double weinberg_step_length_m(double acceleration_range_mps2, double k) {
  return k * std::pow(std::max(acceleration_range_mps2, 0.0), 0.25);
}

double fit_weinberg_k(const std::vector<Step>& steps, double walked_distance_m) {
  double sum = 0.0;
  for (const Step& step : steps) sum += weinberg_step_length_m(step.acceleration_range_mps2, 1.0);
  require(sum > 0.0, "weinberg_k", "calibration walk has no steps");
  return walked_distance_m / sum;
}

StepOdometry::StepOdometry(const StepOdometryOptions& options)
    : options_((options.validate(), options)), detector_(options.detector) {}

Odometry StepOdometry::update(const ImuSample& sample) {
  const Eigen::Quaterniond orientation =
      sample.orientation.value_or(Eigen::Quaterniond::Identity());
  const double yaw = Attitude::from_quaternion(orientation).yaw_rad;
  const double dt = started_ ? sample.timestamp_s - current_.timestamp_s : 0.0;
  last_step_ = detector_.update(sample);
  const std::optional<Step>& step = last_step_;
  double advance_m = 0.0;
  if (options_.mode == StepOdometryMode::kFixedSpeed) {
    if (detector_.walking() && dt > 0.0) advance_m = options_.walking_speed_mps * dt;
  } else if (step) {
    // A step longer than 2 s apart from the previous one starts a new walk: no speed yet.
    const double interval = last_step_s_ ? sample.timestamp_s - *last_step_s_ : 0.0;
    step_interval_s_ =
        interval >= options_.detector.min_step_interval_s && interval <= 2.0 ? interval : 0.0;
    const double length =
        weinberg_step_length_m(step->acceleration_range_mps2, options_.weinberg_k) *
        (step_interval_s_ > 0.0 ? 1.0 : options_.first_step_fraction);
    step_distance_m_ += length;
    advance_m = step_distance_m_ - distance_m_;  // corrects the prediction since the last step
    step_speed_mps_ = step_interval_s_ > 0.0 ? length / step_interval_s_ : 0.0;
    last_step_s_ = sample.timestamp_s;
  } else if (last_step_s_ && dt > 0.0 && sample.timestamp_s - *last_step_s_ <= step_interval_s_) {
    advance_m = step_speed_mps_ * dt;
  }
  const Eigen::Vector2d position =
      current_.pose.translation() + advance_m * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  current_.pose = Pose2(position, yaw);
  current_.translational_velocity_mps = dt > 0.0 ? advance_m / dt : 0.0;
  current_.timestamp_s = sample.timestamp_s;
  distance_m_ += advance_m;
  started_ = true;
  return current_;
}

}  // namespace laserslam

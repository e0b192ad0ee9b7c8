#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/perception/step_detector.h"
#include "laserslam/sensors/odometry.h"

namespace laserslam {

enum class StepOdometryMode {
  kFixedSpeed,  // the helmet paper: walking → move at a set speed along the IMU heading
  kStepLength,  // count steps, each as long as the Weinberg model says
};

inline std::array<std::pair<StepOdometryMode, std::string_view>, 2> enum_names(StepOdometryMode) {
  return {{{StepOdometryMode::kFixedSpeed, "fixed_speed"},
           {StepOdometryMode::kStepLength, "step_length"}}};
}

struct StepOdometryOptions {
  StepOdometryMode mode = StepOdometryMode::kFixedSpeed;
  double walking_speed_mps = 1.35;
  // Weinberg (2002): step length = K · (a_max − a_min)^¼ of the vertical acceleration over the
  // step. K depends on the person and on where the IMU sits; calibrate_weinberg_k() fits it.
  double weinberg_k = 0.5;
  // The first acceleration peak after standing ends the first half step (the head moves from
  // between the feet to over the leading foot), so the step that starts a walk counts this
  // fraction of its Weinberg length. At 1 the first steps overshoot by half a step, which stays
  // in the estimate wherever the walk starts along a wall with nothing ahead in range.
  double first_step_fraction = 0.5;
  StepDetectorOptions detector;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("mode", mode);
    v("walking_speed_mps", walking_speed_mps);
    v("weinberg_k", weinberg_k);
    v("first_step_fraction", first_step_fraction);
    v("detector", detector);
  }
  void validate() const;
};

// Odometry for a walking person from the IMU alone: position integrated along the IMU heading,
// heading = IMU yaw. Feed every IMU sample; the pose is the odometry at that sample's time.
// Step-length mode: a step is only known once it is complete, so between steps the position
// moves on at the last step's speed (for at most one step period), and each detected step
// corrects the distance to the sum of the step lengths: no staircase, no lost distance.
class StepOdometry {
 public:
  explicit StepOdometry(const StepOdometryOptions& options);

  Odometry update(const ImuSample& sample);

  const Odometry& current() const { return current_; }
  const StepDetector& detector() const { return detector_; }
  // The step completed by the last update(), if any.
  const std::optional<Step>& last_step() const { return last_step_; }
  double distance_m() const { return distance_m_; }
  // Step-length mode: the sum of the detected steps' lengths.
  double step_distance_m() const { return step_distance_m_; }

 private:
  StepOdometryOptions options_;
  StepDetector detector_;
  Odometry current_;
  std::optional<Step> last_step_;
  bool started_ = false;
  double distance_m_ = 0.0;
  double step_distance_m_ = 0.0;
  std::optional<double> last_step_s_;
  double step_interval_s_ = 0.0;
  double step_speed_mps_ = 0.0;
};

double weinberg_step_length_m(double acceleration_range_mps2, double k);
// The K that makes the steps of a calibration walk add up to its known length.
double fit_weinberg_k(const std::vector<Step>& steps, double walked_distance_m);

}  // namespace laserslam

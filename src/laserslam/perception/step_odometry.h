#pragma once

#include <array>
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
  StepDetectorOptions detector;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("mode", mode);
    v("walking_speed_mps", walking_speed_mps);
    v("weinberg_k", weinberg_k);
    v("detector", detector);
  }
  void validate() const;
};

// Odometry for a walking person from the IMU alone: position integrated along the IMU heading,
// heading = IMU yaw. Feed every IMU sample; the pose is the odometry at that sample's time.
class StepOdometry {
 public:
  explicit StepOdometry(const StepOdometryOptions& options);

  Odometry update(const ImuSample& sample);

  const Odometry& current() const { return current_; }
  const StepDetector& detector() const { return detector_; }
  double distance_m() const { return distance_m_; }

 private:
  StepOdometryOptions options_;
  StepDetector detector_;
  Odometry current_;
  bool started_ = false;
  double distance_m_ = 0.0;
};

double weinberg_step_length_m(double acceleration_range_mps2, double k);
// The K that makes the steps of a calibration walk add up to its known length.
double fit_weinberg_k(const std::vector<Step>& steps, double walked_distance_m);

}  // namespace laserslam

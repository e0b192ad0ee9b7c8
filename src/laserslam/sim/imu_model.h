#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/sensors/imu_sample.h"
#include "laserslam/sim/motion.h"

namespace laserslam {

// An XSens-class IMU: accelerometer (specific force, gravity included), gyroscope, magnetometer
// and the fused orientation (sensor -> world), each with white noise; constant biases drawn
// once per run; a slow drift of the fused yaw (linear plus random walk), as indoors the
// magnetometer cannot hold the heading.
struct ImuModelOptions {
  bool enabled = true;
  double rate_hz = 100.0;
  double gravity_mps2 = 9.80665;
  double accel_noise_mps2 = 0.02;  // white noise, per sample, per axis
  double accel_bias_mps2 = 0.02;   // sigma of the per-run constant bias, per axis
  double gyro_noise_radps = 0.003;
  double gyro_bias_radps = 0.001;
  double orientation_noise_deg = 0.1;  // white noise on the fused roll, pitch and yaw
  double yaw_drift_deg_per_min = 0.5;  // linear drift of the fused yaw
  double yaw_random_walk_deg_per_sqrt_s = 0.01;
  std::vector<double> magnetic_field_enu = {0.0, 0.21, -0.43};  // gauss (Central Europe)
  double magnetic_noise = 0.002;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz);
    v("gravity_mps2", gravity_mps2);
    v("accel_noise_mps2", accel_noise_mps2);
    v("accel_bias_mps2", accel_bias_mps2);
    v("gyro_noise_radps", gyro_noise_radps);
    v("gyro_bias_radps", gyro_bias_radps);
    v("orientation_noise_deg", orientation_noise_deg);
    v("yaw_drift_deg_per_min", yaw_drift_deg_per_min);
    v("yaw_random_walk_deg_per_sqrt_s", yaw_random_walk_deg_per_sqrt_s);
    v("magnetic_field_enu", magnetic_field_enu);
    v("magnetic_noise", magnetic_noise);
  }
  void validate() const;
  // The same IMU with every error source off (for exact tests).
  ImuModelOptions noiseless() const;
};

// Samples must be requested in non-decreasing time (the yaw random walk advances).
class ImuSimulator {
 public:
  ImuSimulator(const ImuModelOptions& options, Rng rng);

  // Reading of an IMU whose frame moves with `kinematics` (see frame_kinematics).
  ImuSample sample(const Kinematics& kinematics, double timestamp_s);

  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  double yaw_drift_rad() const { return yaw_drift_rad_; }

 private:
  ImuModelOptions options_;
  Rng rng_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  double yaw_walk_rad_ = 0.0;
  double yaw_drift_rad_ = 0.0;
  double last_time_s_ = 0.0;
  bool started_ = false;
};

}  // namespace laserslam

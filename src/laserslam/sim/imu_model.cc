#include "laserslam/sim/imu_model.h"

#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {
namespace {

Eigen::Vector3d normal3(Rng& rng, double sigma) {
  const double x = standard_normal(rng);
  const double y = standard_normal(rng);
  const double z = standard_normal(rng);
  return sigma * Eigen::Vector3d(x, y, z);
}

}  // namespace

void ImuModelOptions::validate() const {
  require_positive(rate_hz, "rate_hz");
  require(rate_hz <= 2000.0, "rate_hz", "must be <= 2000");
  require_positive(gravity_mps2, "gravity_mps2");
  require_non_negative(accel_noise_mps2, "accel_noise_mps2");
  require_non_negative(accel_bias_mps2, "accel_bias_mps2");
  require_non_negative(gyro_noise_radps, "gyro_noise_radps");
  require_non_negative(gyro_bias_radps, "gyro_bias_radps");
  require_non_negative(orientation_noise_deg, "orientation_noise_deg");
  require(std::isfinite(yaw_drift_deg_per_min), "yaw_drift_deg_per_min", "must be finite");
  require_non_negative(yaw_random_walk_deg_per_sqrt_s, "yaw_random_walk_deg_per_sqrt_s");
  require(magnetic_field_enu.size() == 3, "magnetic_field_enu", "expected [east, north, up]");
  require_non_negative(magnetic_noise, "magnetic_noise");
}

ImuModelOptions ImuModelOptions::noiseless() const {
  ImuModelOptions o = *this;
  o.accel_noise_mps2 = o.accel_bias_mps2 = 0.0;
  o.gyro_noise_radps = o.gyro_bias_radps = 0.0;
  o.orientation_noise_deg = o.yaw_drift_deg_per_min = o.yaw_random_walk_deg_per_sqrt_s = 0.0;
  o.magnetic_noise = 0.0;
  return o;
}

ImuSimulator::ImuSimulator(const ImuModelOptions& options, Rng rng)
    : options_(options), rng_(std::move(rng)) {
  options_.validate();
  accel_bias_ = normal3(rng_, options_.accel_bias_mps2);
  gyro_bias_ = normal3(rng_, options_.gyro_bias_radps);
}

ImuSample ImuSimulator::sample(const Kinematics& k, double t) {
  const double dt = started_ ? std::max(0.0, t - last_time_s_) : 0.0;
  started_ = true;
  last_time_s_ = t;
  yaw_walk_rad_ +=
      deg_to_rad(options_.yaw_random_walk_deg_per_sqrt_s) * std::sqrt(dt) * standard_normal(rng_);
  yaw_drift_rad_ += deg_to_rad(options_.yaw_drift_deg_per_min) / 60.0 * dt;

  const Eigen::Matrix3d& r = k.pose.linear();
  const Eigen::Vector3d gravity(0.0, 0.0, -options_.gravity_mps2);
  ImuSample imu;
  imu.timestamp_s = t;
  // Specific force: what a proof mass feels, f = Rᵀ (a - g); at rest and level (0, 0, +g).
  imu.linear_acceleration_mps2 = r.transpose() * (k.acceleration_mps2 - gravity) + accel_bias_ +
                                 normal3(rng_, options_.accel_noise_mps2);
  imu.angular_velocity_radps =
      k.angular_velocity_radps + gyro_bias_ + normal3(rng_, options_.gyro_noise_radps);
  const Eigen::Vector3d field(options_.magnetic_field_enu[0], options_.magnetic_field_enu[1],
                              options_.magnetic_field_enu[2]);
  imu.magnetic_field = r.transpose() * field + normal3(rng_, options_.magnetic_noise);
  Attitude attitude = Attitude::from_matrix(r);
  const Eigen::Vector3d noise = normal3(rng_, deg_to_rad(options_.orientation_noise_deg));
  attitude.roll_rad += noise.x();
  attitude.pitch_rad += noise.y();
  attitude.yaw_rad = normalize_angle(attitude.yaw_rad + noise.z() + yaw_drift_rad_ + yaw_walk_rad_);
  imu.orientation = attitude.quaternion();
  return imu;
}

}  // namespace laserslam

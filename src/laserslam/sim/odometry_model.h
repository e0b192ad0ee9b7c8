#pragma once

#include "laserslam/common/random.h"
#include "laserslam/geometry/pose2.h"
#include "laserslam/sensors/odometry.h"

namespace laserslam {

// Wheel odometry: each increment of the true motion (travel d, turn a) is read with a
// systematic scale error and Gaussian noise whose variance grows linearly with the motion,
//   d' = d (1 + translation_scale_error) + N(0, k_t² |d|)
//   a' = a (1 + rotation_scale_error) + N(0, k_rd² |d| + k_ra² |a|),
// i.e. the error after 1 m of travel has sigma k_t (metres) and k_rd (rad), after 1 rad of
// turning k_ra. Because variances add, the statistics do not depend on how often the odometry
// is read (unlike a per-reading alpha model, which gives less noise at a higher rate).
struct OdometryModelOptions {
  bool enabled = true;
  double rate_hz = 20.0;
  double translation_noise_m_per_sqrt_m = 0.01;
  double rotation_noise_rad_per_sqrt_m = 0.005;
  double rotation_noise_rad_per_sqrt_rad = 0.02;
  double translation_scale_error = 0.005;
  double rotation_scale_error = 0.01;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz);
    v("translation_noise_m_per_sqrt_m", translation_noise_m_per_sqrt_m);
    v("rotation_noise_rad_per_sqrt_m", rotation_noise_rad_per_sqrt_m);
    v("rotation_noise_rad_per_sqrt_rad", rotation_noise_rad_per_sqrt_rad);
    v("translation_scale_error", translation_scale_error);
    v("rotation_scale_error", rotation_scale_error);
  }
  void validate() const;
};

// Integrates noisy increments of the true motion; the odometry frame starts at the identity
// (as a robot's wheel odometry does when switched on). Updates must come in time order.
class OdometrySimulator {
 public:
  OdometrySimulator(const OdometryModelOptions& options, Rng rng, const Pose2& initial_true_pose);

  // The reading at `timestamp_s` when the platform truly is at `true_pose`.
  Odometry update(double timestamp_s, const Pose2& true_pose);
  const Pose2& pose() const { return odometry_pose_; }

 private:
  OdometryModelOptions options_;
  Rng rng_;
  Pose2 last_true_pose_;
  Pose2 odometry_pose_;
  double last_time_s_ = 0.0;
  bool started_ = false;
};

}  // namespace laserslam

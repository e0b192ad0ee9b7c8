#include "laserslam/sim/motion.h"

#include <algorithm>
#include <stdexcept>

namespace laserslam {

Kinematics frame_kinematics(const Motion& motion, const Eigen::Isometry3d& mount, double t,
                            double h) {
  const Eigen::Isometry3d before = motion.base_pose(t - h) * mount;
  const Eigen::Isometry3d now = motion.base_pose(t) * mount;
  const Eigen::Isometry3d after = motion.base_pose(t + h) * mount;
  Kinematics k;
  k.pose = now;
  k.velocity_mps = (after.translation() - before.translation()) / (2.0 * h);
  k.acceleration_mps2 =
      (after.translation() - 2.0 * now.translation() + before.translation()) / (h * h);
  // Body rates: R(t)ᵀ·Ṙ(t) ≈ log(R(t-h)ᵀ·R(t+h)) / 2h, expressed in the frame at t.
  const Eigen::AngleAxisd delta(before.linear().transpose() * after.linear());
  const Eigen::Vector3d rotation_vector_in_before = delta.axis() * delta.angle();
  // The rotation vector is the same in the frame at t up to O(h²).
  k.angular_velocity_radps = rotation_vector_in_before / (2.0 * h);
  return k;
}

SampledMotion::SampledMotion(Trajectory samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("SampledMotion needs at least one sample");
}

Pose2 SampledMotion::planar_pose(double t) const {
  if (t <= samples_.front().timestamp_s) return samples_.front().pose;
  if (t >= samples_.back().timestamp_s) return samples_.back().pose;
  const auto after =
      std::upper_bound(samples_.begin(), samples_.end(), t,
                       [](double time, const StampedPose2& s) { return time < s.timestamp_s; });
  const auto before = after - 1;
  const double span = after->timestamp_s - before->timestamp_s;
  const double u = span > 0.0 ? (t - before->timestamp_s) / span : 0.0;
  return interpolate(before->pose, after->pose, u);
}

Eigen::Isometry3d SampledMotion::base_pose(double t) const { return to_isometry(planar_pose(t)); }

Eigen::Isometry3d to_isometry(const Pose2& pose, double z_m) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.x(), pose.y(), z_m);
  return transform;
}

double smoothstep(double u) {
  const double x = std::clamp(u, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace laserslam

#include "laserslam/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

Eigen::Isometry3d tilt_transform(double tilt_rad) {
  Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
  tilt.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return tilt;
}

}  // namespace

std::vector<double> regular_times(double start_s, double end_s, double rate_hz) {
  std::vector<double> times;
  for (std::size_t k = 0;; ++k) {
    const double t = start_s + static_cast<double>(k) / rate_hz;
    if (t > end_s + 1e-9) break;
    times.push_back(t);
  }
  return times;
}

Simulation::Simulation(SimulationSetup setup)
    : setup_(std::move(setup)),
      laser_(setup_.laser),
      laser_rng_(make_rng(setup_.seed, kLaserStream)),
      last_time_s_(setup_.motion ? setup_.motion->start_time_s() : 0.0) {
  if (!setup_.world || !setup_.motion)
    throw ConfigError("simulation", "needs a world and a motion");
  validate_nested(setup_.laser_mount, "laser_mount");
  for (std::size_t i = 1; i < setup_.scan_times_s.size(); ++i) {
    if (!(setup_.scan_times_s[i] > setup_.scan_times_s[i - 1])) {
      throw ConfigError("scan_times", "scan times must increase");
    }
  }
  if (setup_.imu.enabled) imu_.emplace(setup_.imu, make_rng(setup_.seed, kImuStream));
  if (setup_.gps.enabled) gps_.emplace(setup_.gps, make_rng(setup_.seed, kGpsStream));
  if (setup_.odometry.enabled) {
    odometry_.emplace(setup_.odometry, make_rng(setup_.seed, kOdometryStream),
                      planar_pose(setup_.motion->base_pose(start_time_s())));
  }
}

double Simulation::start_time_s() const { return setup_.motion->start_time_s(); }
double Simulation::end_time_s() const { return setup_.motion->end_time_s(); }

Eigen::Isometry3d Simulation::laser_pose(double t) const {
  return setup_.motion->base_pose(t) * setup_.laser_mount.transform() *
         tilt_transform(setup_.motion->gimbal_tilt_rad(t));
}

Eigen::Isometry3d Simulation::imu_pose(double t) const {
  return setup_.motion->base_pose(t) * setup_.imu_mount.transform();
}

double Simulation::stream_time(double rate_hz, std::size_t index) const {
  const double t = start_time_s() + static_cast<double>(index) / rate_hz;
  return t <= end_time_s() + 1e-9 ? t : kNever;
}

double Simulation::fraction_consumed() const {
  const double span = end_time_s() - start_time_s();
  return span > 0.0 ? std::clamp((last_time_s_ - start_time_s()) / span, 0.0, 1.0) : 1.0;
}

void Simulation::emit_scan(double t) {
  ScanTruth truth;
  truth.timestamp_s = t;
  truth.base_pose = setup_.motion->base_pose(t);
  truth.tilt_rad = setup_.motion->gimbal_tilt_rad(t);
  truth.laser_pose =
      truth.base_pose * setup_.laser_mount.transform() * tilt_transform(truth.tilt_rad);
  truth.base = planar_pose(truth.base_pose);

  const auto start = std::chrono::steady_clock::now();
  LaserScan scan = laser_.scan(*setup_.world, truth.laser_pose, t, &laser_rng_);
  statistics_.ray_casting_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scan.laser_offset = setup_.laser_mount.planar();
  std::optional<Pose2> odometry_pose;
  if (odometry_) odometry_pose = odometry_->update(t, truth.base).pose;
  scan.odometry_pose = odometry_pose;
  switch (setup_.log_pose) {
    case LogPose::kNone:
      break;
    case LogPose::kOdometry:
      if (odometry_pose) scan.laser_pose = *odometry_pose * scan.laser_offset;
      break;
    case LogPose::kTruth:
      scan.laser_pose = truth.base * scan.laser_offset;
      scan.odometry_pose = truth.base;
      break;
  }
  ++statistics_.scans;
  statistics_.beams += scan.size();
  statistics_.hits += scan.hit_count();

  if (setup_.has_gimbal) pending_.emplace_back(GimbalState{t, truth.tilt_rad});
  pending_.emplace_back(TruePose{t, truth.base, odometry_pose.value_or(Pose2())});
  pending_.emplace_back(std::move(scan));
  truth_.push_back(truth);
}

std::optional<Measurement> Simulation::next() {
  if (!pending_.empty()) {
    Measurement m = std::move(pending_.front());
    pending_.pop_front();
    return m;
  }
  const double t_scan =
      next_scan_ < setup_.scan_times_s.size() ? setup_.scan_times_s[next_scan_] : kNever;
  const double t_odometry =
      odometry_ ? stream_time(setup_.odometry.rate_hz, next_odometry_) : kNever;
  const double t_imu = imu_ ? stream_time(setup_.imu.rate_hz, next_imu_) : kNever;
  const double t_gps = gps_ ? stream_time(setup_.gps.rate_hz, next_gps_) : kNever;
  const double t = std::min({t_scan, t_odometry, t_imu, t_gps});
  if (t == kNever) {
    last_time_s_ = end_time_s();
    return std::nullopt;
  }
  last_time_s_ = t;
  if (t == t_scan) {
    ++next_scan_;
    emit_scan(t);
    return next();
  }
  if (t == t_odometry) {
    ++next_odometry_;
    ++statistics_.odometry_readings;
    return odometry_->update(t, planar_pose(setup_.motion->base_pose(t)));
  }
  if (t == t_imu) {
    ++next_imu_;
    ++statistics_.imu_samples;
    return imu_->sample(frame_kinematics(*setup_.motion, setup_.imu_mount.transform(), t), t);
  }
  ++next_gps_;
  ++statistics_.gps_fixes;
  return gps_->fix((setup_.motion->base_pose(t) * setup_.gps_mount.transform()).translation(), t);
}

}  // namespace laserslam

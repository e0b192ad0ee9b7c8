#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/sensors/measurement.h"
#include "laserslam/sim/gps_model.h"
#include "laserslam/sim/imu_model.h"
#include "laserslam/sim/laser_model.h"
#include "laserslam/sim/motion.h"
#include "laserslam/sim/mount.h"
#include "laserslam/sim/odometry_model.h"
#include "laserslam/sim/ray_caster.h"

namespace laserslam {

// Which pose a simulated scan carries in its CARMEN pose fields: none (all zero: the helmet and
// the mower have no wheel odometry), the noisy wheel odometry (a raw robot log), or the truth
// (a "corrected" log that `laserslam map` turns straight into the true map).
enum class LogPose { kNone, kOdometry, kTruth };

inline constexpr std::array<std::pair<LogPose, std::string_view>, 3> enum_names(LogPose) {
  return {{{LogPose::kNone, "none"}, {LogPose::kOdometry, "odometry"}, {LogPose::kTruth, "truth"}}};
}

// Noise streams of a run: make_rng(seed, stream), one per noise source.
enum SimStream : std::uint64_t {
  kLaserStream = 1,
  kImuStream = 2,
  kGpsStream = 3,
  kOdometryStream = 4,
  kMotionStream = 5,
};

// Everything a simulated run is made of.
struct SimulationSetup {
  std::string name = "sim";
  std::shared_ptr<const RayCaster> world;
  std::shared_ptr<const Motion> motion;
  std::vector<double> scan_times_s;  // increasing; scans happen exactly then
  bool has_gimbal = false;           // emit a GimbalState before every scan
  LaserModelOptions laser;
  Mount laser_mount;
  ImuModelOptions imu;  // imu.enabled etc.
  Mount imu_mount;
  GpsModelOptions gps;
  Mount gps_mount;  // the antenna
  OdometryModelOptions odometry;
  LogPose log_pose = LogPose::kNone;
  std::uint64_t seed = 1;
};

// Ground truth of one simulated scan.
struct ScanTruth {
  double timestamp_s = 0.0;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d laser_pose = Eigen::Isometry3d::Identity();  // including the gimbal tilt
  double tilt_rad = 0.0;
  Pose2 base;  // planar truth (TRUEPOS, truth.tum)
};

struct SimulationStatistics {
  std::size_t scans = 0;
  std::size_t beams = 0;
  std::size_t hits = 0;
  std::size_t imu_samples = 0;
  std::size_t gps_fixes = 0;
  std::size_t odometry_readings = 0;
  double ray_casting_s = 0.0;  // wall time spent in laser simulation (not deterministic)
};

// Runs a planned motion through the sensor models and yields the measurements in time order:
// a MeasurementSource like a log reader. Per scan it yields, with the scan's time stamp and in
// this order, GimbalState (platforms with a gimbal), TruePose, then the LaserScan; IMU, GPS
// and Odometry readings come at their own rates. At equal times: scan bundle, odometry, IMU,
// GPS. Deterministic for a given setup and seed.
class Simulation : public MeasurementSource {
 public:
  explicit Simulation(SimulationSetup setup);

  std::optional<Measurement> next() override;
  double fraction_consumed() const override;
  std::string name() const override { return setup_.name; }

  const SimulationSetup& setup() const { return setup_; }
  const RayCaster& world() const { return *setup_.world; }
  const Motion& motion() const { return *setup_.motion; }
  const std::vector<ScanTruth>& scan_truth() const { return truth_; }
  const SimulationStatistics& statistics() const { return statistics_; }
  const LaserSimulator& laser() const { return laser_; }
  double start_time_s() const;
  double end_time_s() const;
  // The sensor's 6-DoF pose in the world at any time (laser includes the gimbal tilt).
  Eigen::Isometry3d laser_pose(double timestamp_s) const;
  Eigen::Isometry3d imu_pose(double timestamp_s) const;

 private:
  void emit_scan(double t);
  double stream_time(double rate_hz, std::size_t index) const;

  SimulationSetup setup_;
  LaserSimulator laser_;
  Rng laser_rng_;
  std::optional<ImuSimulator> imu_;
  std::optional<GpsSimulator> gps_;
  std::optional<OdometrySimulator> odometry_;
  std::size_t next_scan_ = 0;
  std::size_t next_imu_ = 0;
  std::size_t next_gps_ = 0;
  std::size_t next_odometry_ = 0;
  double last_time_s_;
  std::deque<Measurement> pending_;
  std::vector<ScanTruth> truth_;
  SimulationStatistics statistics_;
};

// Scan times at `rate_hz` covering [start, end] of a motion.
std::vector<double> regular_times(double start_s, double end_s, double rate_hz);

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam::testing {

// A small world of line segments with exact ray casting, and a robot driving through it with
// noisy odometry: ground truth for SLAM tests that must run in seconds (the full simulator lives
// in src/laserslam/sim).
struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

struct ScanGeometry {
  double angle_min_rad = -1.5707963267948966;  // 180° at 1°
  double angle_increment_rad = 0.017453292519943295;
  std::size_t beams = 181;
  double range_max_m = 20.0;
};

class SyntheticWorld {
 public:
  explicit SyntheticWorld(std::vector<Segment> segments) : segments_(std::move(segments)) {}

  // A rectangular corridor loop, 2 m wide around a 14 m × 8 m block (outer walls x, y in
  // [0, 18] × [0, 12], shifted by 2.5 cm onto 5 cm cell centres), with boxes along the walls
  // so that no stretch is featureless.
  static SyntheticWorld office_loop();
  // A straight featureless corridor `length` long and `width` wide along x, centred on y = 0
  // (width 2.05 puts both walls on 5 cm cell centres).
  static SyntheticWorld corridor(double length_m, double width_m);

  // Range along a ray from `origin` at `angle` (map frame); range_max when nothing is hit.
  double cast(const Eigen::Vector2d& origin, double angle_rad, double range_max_m) const;
  // A scan from the laser at `laser_pose`, exact ranges plus N(0, range_noise²).
  LaserScan scan(const Pose2& laser_pose, const ScanGeometry& geometry, double range_noise_m,
                 std::uint64_t seed, double timestamp_s) const;

  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;
};

struct DriveOptions {
  double step_m = 0.1;              // distance between scans
  double rotation_step_rad = 0.05;  // at most this much turn between scans
  double scan_period_s = 0.1;
  double range_noise_m = 0.01;
  // Odometry: systematic scale errors plus random noise per step.
  double odometry_translation_scale = 1.02;
  double odometry_rotation_scale = 1.03;
  double odometry_translation_noise = 0.01;  // sigma per m
  double odometry_rotation_noise = 0.02;     // sigma per rad, plus per m below
  double odometry_rotation_noise_per_m = 0.005;
  std::uint64_t seed = 7;
  ScanGeometry geometry;
};

struct SyntheticLog {
  std::vector<LaserScan> scans;  // odometry_pose noisy, laser_pose = odometry (a raw log)
  Trajectory truth;              // true base poses at the scans
  Trajectory odometry;
};

// Drives along `waypoints` (closed by returning to the first when `loop` is set).
SyntheticLog drive(const SyntheticWorld& world, const std::vector<Eigen::Vector2d>& waypoints,
                   bool loop, const DriveOptions& options);
// The office loop driven once around plus `extra_m` past the start (to close the loop).
SyntheticLog office_loop_log(const DriveOptions& options = {}, double extra_m = 4.0);

// A source that yields a fixed list of measurements.
class VectorSource : public MeasurementSource {
 public:
  explicit VectorSource(std::vector<Measurement> measurements, std::string name = "synthetic")
      : measurements_(std::move(measurements)), name_(std::move(name)) {}
  explicit VectorSource(const std::vector<LaserScan>& scans, std::string name = "synthetic");
  std::optional<Measurement> next() override;
  double fraction_consumed() const override;
  std::string name() const override { return name_; }

 private:
  std::vector<Measurement> measurements_;
  std::size_t next_ = 0;
  std::string name_;
};

// Translational RMS error of `estimate` against `truth` after aligning the first poses
// (both one pose per scan, same order).
double rms_error_m(const Trajectory& estimate, const Trajectory& truth);
// Same after the best SE(2) alignment (least squares over translations).
double aligned_rms_error_m(const Trajectory& estimate, const Trajectory& truth);

}  // namespace laserslam::testing

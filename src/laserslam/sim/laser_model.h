#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/sim/ray_caster.h"

namespace laserslam {

// A 2D laser range finder as a simulator sees it: beam fan, range limits, noise, scan rate.
// Presets carry the data-sheet values of the lasers the three seed systems used.
struct LaserModelOptions {
  std::string model = "custom";  // informational: hokuyo-urg-04lx, sick-lms200, sick-lms100
  double angle_min_deg = -90.0;
  double angle_increment_deg = 1.0;
  int beams = 181;
  double range_min_m = 0.0;
  double range_max_m = 8.0;
  // Gaussian range noise: sigma = range_noise_m + range_noise_per_m * range.
  double range_noise_m = 0.01;
  double range_noise_per_m = 0.0;
  double range_resolution_m = 0.001;  // readings are rounded to this step (0: not rounded)
  // Beams meeting a surface more obliquely than this (angle between beam and surface normal)
  // return nothing, as real lasers lose the echo at grazing incidence.
  double max_incidence_deg = 86.0;
  double dropout_probability = 0.0;  // random lost echoes
  double scan_rate_hz = 10.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("model", model);
    v("angle_min_deg", angle_min_deg);
    v("angle_increment_deg", angle_increment_deg);
    v("beams", beams);
    v("range_min_m", range_min_m);
    v("range_max_m", range_max_m);
    v("range_noise_m", range_noise_m);
    v("range_noise_per_m", range_noise_per_m);
    v("range_resolution_m", range_resolution_m);
    v("max_incidence_deg", max_incidence_deg);
    v("dropout_probability", dropout_probability);
    v("scan_rate_hz", scan_rate_hz);
  }
  void validate() const;
  double fov_deg() const { return angle_increment_deg * (beams - 1); }
};

// Hokuyo URG-04LX as used on the helmet: 682 beams of 360°/1024 (239.8°), 0.02-4 m, 10 Hz,
// sigma 10 mm + 0.5 % of range (data sheet: ±10 mm to 1 m, ±1 % beyond).
LaserModelOptions hokuyo_urg_04lx();
// Hokuyo UST-10LX (Ethernet, SCIP 2.0): 1081 beams of 0.25° over 270°, 0.06-10 m, 40 Hz,
// sigma 40 mm (data sheet).
LaserModelOptions hokuyo_ust_10lx();
// SICK LMS200 in 8 m mm-mode on the lawn mower: 361 beams over 180° at 0.5°, sigma 10 mm.
LaserModelOptions sick_lms200();
// SICK LMS100 on the wheelchair: 541 beams over 270° at 0.5°, 0.5-18 m, 50 Hz, sigma 12 mm.
LaserModelOptions sick_lms100();
// By model name (hokuyo-urg-04lx, hokuyo-ust-10lx, sick-lms200, sick-lms100); nullopt when unknown.
std::optional<LaserModelOptions> laser_model_preset(const std::string& name);
std::vector<std::string> laser_model_names();

// Simulates scans with a RayCaster. Beams that hit nothing within range, meet a surface at
// grazing incidence or drop out read exactly range_max_m (a no-return, see LaserScan); beams
// closer than range_min_m read 0 (also a no-return, never free-space evidence).
class LaserSimulator {
 public:
  explicit LaserSimulator(const LaserModelOptions& options);

  // A scan from a laser at `laser_pose` (laser frame -> world; beams in the laser's x-y plane).
  // Noise comes from `rng`; without one the ranges are exact (still rounded and limited).
  LaserScan scan(const RayCaster& caster, const Eigen::Isometry3d& laser_pose, double timestamp_s,
                 Rng* rng) const;
  // The exact hit of one beam (what the noise is added to).
  RayHit beam_hit(const RayCaster& caster, const Eigen::Isometry3d& laser_pose,
                  std::size_t beam) const;
  Eigen::Vector3d beam_direction(const Eigen::Isometry3d& laser_pose, std::size_t beam) const;

  const LaserModelOptions& options() const { return options_; }
  std::size_t beams() const { return cos_.size(); }
  float no_return_range() const { return no_return_range_; }

 private:
  LaserModelOptions options_;
  std::vector<double> cos_;
  std::vector<double> sin_;
  double cos_max_incidence_;
  float no_return_range_;
};

}  // namespace laserslam

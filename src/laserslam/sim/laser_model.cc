#include "laserslam/sim/laser_model.h"

#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void LaserModelOptions::validate() const {
  require(std::isfinite(angle_min_deg), "angle_min_deg", "must be finite");
  require_positive(angle_increment_deg, "angle_increment_deg");
  require_in_range(beams, 1, 100000, "beams");
  require(fov_deg() <= 360.0 + 1e-9, "beams", "beams * angle_increment_deg exceeds 360°");
  require_non_negative(range_min_m, "range_min_m");
  require(range_max_m > range_min_m && std::isfinite(range_max_m), "range_max_m",
          "must be finite and above range_min_m");
  require_non_negative(range_noise_m, "range_noise_m");
  require_non_negative(range_noise_per_m, "range_noise_per_m");
  require_non_negative(range_resolution_m, "range_resolution_m");
  require_in_range(max_incidence_deg, 0.0, 90.0, "max_incidence_deg");
  require_in_range(dropout_probability, 0.0, 1.0, "dropout_probability");
  require_positive(scan_rate_hz, "scan_rate_hz");
  require(scan_rate_hz <= 1000.0, "scan_rate_hz", "must be <= 1000");
}

LaserModelOptions hokuyo_urg_04lx() {
  LaserModelOptions o;
  o.model = "hokuyo-urg-04lx";
  o.angle_increment_deg = 360.0 / 1024.0;
  o.beams = 682;  // steps 44..725 of the 1024-step revolution
  o.angle_min_deg = (44 - 384) * o.angle_increment_deg;  // step 384 looks straight ahead
  o.range_min_m = 0.02;
  o.range_max_m = 4.0;
  o.range_noise_m = 0.01;
  o.range_noise_per_m = 0.005;
  o.scan_rate_hz = 10.0;
  return o;
}

LaserModelOptions sick_lms200() {
  LaserModelOptions o;
  o.model = "sick-lms200";
  o.angle_min_deg = -90.0;
  o.angle_increment_deg = 0.5;
  o.beams = 361;
  o.range_min_m = 0.0;
  o.range_max_m = 8.0;
  o.range_noise_m = 0.01;
  o.scan_rate_hz = 5.0;  // 361 readings over a 38.4 kBd serial line
  return o;
}

LaserModelOptions sick_lms100() {
  LaserModelOptions o;
  o.model = "sick-lms100";
  o.angle_min_deg = -135.0;
  o.angle_increment_deg = 0.5;
  o.beams = 541;
  o.range_min_m = 0.5;
  o.range_max_m = 18.0;
  o.range_noise_m = 0.012;
  o.scan_rate_hz = 50.0;
  return o;
}

LaserModelOptions hokuyo_ust_10lx() {
  LaserModelOptions o;
  o.model = "hokuyo-ust-10lx";
  o.angle_increment_deg = 0.25;  // 1440 steps per revolution
  o.beams = 1081;                // steps 0..1080, step 540 straight ahead
  o.angle_min_deg = -135.0;
  o.range_min_m = 0.06;
  o.range_max_m = 10.0;
  o.range_noise_m = 0.04;  // data sheet: ±40 mm
  o.scan_rate_hz = 40.0;
  return o;
}

std::optional<LaserModelOptions> laser_model_preset(const std::string& name) {
  if (name == "hokuyo-urg-04lx") return hokuyo_urg_04lx();
  if (name == "hokuyo-ust-10lx") return hokuyo_ust_10lx();
  if (name == "sick-lms200") return sick_lms200();
  if (name == "sick-lms100") return sick_lms100();
  return std::nullopt;
}

std::vector<std::string> laser_model_names() {
  return {"hokuyo-urg-04lx", "hokuyo-ust-10lx", "sick-lms200", "sick-lms100"};
}

LaserSimulator::LaserSimulator(const LaserModelOptions& options) : options_(options) {
  options_.validate();
  const auto n = static_cast<std::size_t>(options_.beams);
  cos_.resize(n);
  sin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double angle =
        deg_to_rad(options_.angle_min_deg + static_cast<double>(i) * options_.angle_increment_deg);
    cos_[i] = std::cos(angle);
    sin_[i] = std::sin(angle);
  }
  cos_max_incidence_ = std::cos(deg_to_rad(options_.max_incidence_deg));
  // The float reading that is at or beyond range_max_m, so that it is never taken for a hit.
  no_return_range_ = static_cast<float>(options_.range_max_m);
  if (static_cast<double>(no_return_range_) < options_.range_max_m) {
    no_return_range_ = std::nextafter(no_return_range_, std::numeric_limits<float>::infinity());
  }
}

Eigen::Vector3d LaserSimulator::beam_direction(const Eigen::Isometry3d& laser_pose,
                                               std::size_t beam) const {
  return cos_[beam] * laser_pose.linear().col(0) + sin_[beam] * laser_pose.linear().col(1);
}

RayHit LaserSimulator::beam_hit(const RayCaster& caster, const Eigen::Isometry3d& laser_pose,
                                std::size_t beam) const {
  return caster.cast(laser_pose.translation(), beam_direction(laser_pose, beam),
                     options_.range_max_m);
}

LaserScan LaserSimulator::scan(const RayCaster& caster, const Eigen::Isometry3d& laser_pose,
                               double timestamp_s, Rng* rng) const {
  LaserScan scan;
  scan.timestamp_s = timestamp_s;
  scan.sensor = "ROBOTLASER1";
  scan.angle_min_rad = deg_to_rad(options_.angle_min_deg);
  scan.angle_increment_rad = deg_to_rad(options_.angle_increment_deg);
  scan.range_min_m = options_.range_min_m;
  scan.range_max_m = options_.range_max_m;
  scan.ranges_m.resize(cos_.size());
  const Eigen::Vector3d origin = laser_pose.translation();
  const Eigen::Vector3d x_axis = laser_pose.linear().col(0);
  const Eigen::Vector3d y_axis = laser_pose.linear().col(1);
  // The beam direction is only extended by the slack the noise may need: a wall just beyond
  // range_max_m can still read as a hit when noise pulls it in, exactly as for a real laser.
  const double reach =
      options_.range_max_m +
      4.0 * (options_.range_noise_m + options_.range_noise_per_m * options_.range_max_m);
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    const Eigen::Vector3d direction = cos_[i] * x_axis + sin_[i] * y_axis;
    const RayHit hit =
        caster.cast(origin, direction, rng != nullptr ? reach : options_.range_max_m);
    float reading = no_return_range_;
    const bool echo = hit.hit() && -hit.normal.dot(direction) >= cos_max_incidence_;
    const bool dropped = rng != nullptr && options_.dropout_probability > 0.0 &&
                         uniform01(*rng) < options_.dropout_probability;
    if (echo && !dropped) {
      double range = hit.range_m;
      if (rng != nullptr) {
        range +=
            (options_.range_noise_m + options_.range_noise_per_m * range) * standard_normal(*rng);
      }
      if (options_.range_resolution_m > 0.0) {
        range = std::round(range / options_.range_resolution_m) * options_.range_resolution_m;
      }
      if (range < options_.range_min_m) {
        reading = 0.0F;
      } else if (range < options_.range_max_m) {
        reading = static_cast<float>(range);
        if (static_cast<double>(reading) >= options_.range_max_m) reading = no_return_range_;
      }
    }
    scan.ranges_m[i] = reading;
  }
  return scan;
}

}  // namespace laserslam

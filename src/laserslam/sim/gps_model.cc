#include "laserslam/sim/gps_model.h"

#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"

namespace laserslam {

void GpsModelOptions::validate() const {
  require_positive(rate_hz, "rate_hz");
  require(rate_hz <= 100.0, "rate_hz", "must be <= 100");
  require_non_negative(horizontal_noise_m, "horizontal_noise_m");
  require_non_negative(vertical_noise_m, "vertical_noise_m");
  require_in_range(outlier_probability, 0.0, 1.0, "outlier_probability");
  require_non_negative(outlier_error_m, "outlier_error_m");
  require_in_range(fix_quality, 0, 9, "fix_quality");
  require_in_range(satellites, 0, 99, "satellites");
  require_positive(hdop, "hdop");
  require_in_range(origin_latitude_deg, -89.0, 89.0, "origin_latitude_deg");
  require_in_range(origin_longitude_deg, -180.0, 180.0, "origin_longitude_deg");
  require(std::isfinite(origin_altitude_m), "origin_altitude_m", "must be finite");
}

GpsSimulator::GpsSimulator(const GpsModelOptions& options, Rng rng)
    : options_(options), plane_(options.origin()), rng_(std::move(rng)) {
  options_.validate();
}

GpsFix GpsSimulator::fix(const Eigen::Vector3d& antenna, double t) {
  // Always draw the same numbers per fix, so that switching outliers on does not change the
  // noise of the other fixes.
  const double ex = standard_normal(rng_);
  const double ey = standard_normal(rng_);
  const double ez = standard_normal(rng_);
  const double outlier_draw = uniform01(rng_);
  const double outlier_angle = 2.0 * std::numbers::pi * uniform01(rng_);
  Eigen::Vector3d measured =
      antenna + Eigen::Vector3d(options_.horizontal_noise_m * ex, options_.horizontal_noise_m * ey,
                                options_.vertical_noise_m * ez);
  if (outlier_draw < options_.outlier_probability) {
    measured += options_.outlier_error_m *
                Eigen::Vector3d(std::cos(outlier_angle), std::sin(outlier_angle), 0.0);
    ++outliers_;
  }
  const GeodeticPoint point = plane_.to_geodetic(measured);
  GpsFix fix;
  fix.timestamp_s = t;
  fix.latitude_deg = point.latitude_deg;
  fix.longitude_deg = point.longitude_deg;
  fix.altitude_m = point.altitude_m;
  fix.fix_quality = options_.fix_quality;
  fix.satellites = options_.satellites;
  fix.hdop = options_.hdop;
  return fix;
}

}  // namespace laserslam

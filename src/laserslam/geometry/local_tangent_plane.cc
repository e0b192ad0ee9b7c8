#include "laserslam/geometry/local_tangent_plane.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

constexpr double kA = kWgs84SemiMajorAxisM;
constexpr double kF = kWgs84Flattening;
constexpr double kE2 = kF * (2.0 - kF);  // first eccentricity squared
constexpr double kB = kA * (1.0 - kF);   // semi-minor axis

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& position) {
  const double lat = deg_to_rad(position.latitude_deg);
  const double lon = deg_to_rad(position.longitude_deg);
  const double sin_lat = std::sin(lat);
  // Prime vertical radius of curvature N(φ) = a / sqrt(1 - e² sin²φ).
  const double n = kA / std::sqrt(1.0 - kE2 * sin_lat * sin_lat);
  const double h = position.altitude_m;
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + h) * sin_lat};
}

GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m) {
  const double x = ecef_m.x();
  const double y = ecef_m.y();
  const double z = ecef_m.z();
  const double p = std::hypot(x, y);
  GeodeticPoint result;
  result.longitude_deg = rad_to_deg(std::atan2(y, x));
  if (p < 1e-9) {  // on the polar axis
    result.latitude_deg = z >= 0.0 ? 90.0 : -90.0;
    result.altitude_m = std::abs(z) - kB;
    return result;
  }
  // Fixed-point iteration of tan φ = (z + e² N sin φ) / p; converges in a handful of steps for
  // any point near the surface (Bowring's start value tan φ₀ = z / (p (1 - e²))).
  double lat = std::atan2(z, p * (1.0 - kE2));
  double n = kA;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const double sin_lat = std::sin(lat);
    n = kA / std::sqrt(1.0 - kE2 * sin_lat * sin_lat);
    const double next = std::atan2(z + kE2 * n * sin_lat, p);
    const bool converged = std::abs(next - lat) < 1e-14;
    lat = next;
    if (converged) break;
  }
  const double sin_lat = std::sin(lat);
  n = kA / std::sqrt(1.0 - kE2 * sin_lat * sin_lat);
  result.latitude_deg = rad_to_deg(lat);
  // h from the component along the normal, well conditioned at every latitude.
  result.altitude_m =
      p * std::cos(lat) + z * sin_lat - kA * std::sqrt(1.0 - kE2 * sin_lat * sin_lat);
  return result;
}

LocalTangentPlane::LocalTangentPlane(const GeodeticPoint& origin) : origin_(origin) {
  if (!(std::abs(origin.latitude_deg) <= 90.0) || !(std::abs(origin.longitude_deg) <= 180.0) ||
      !std::isfinite(origin.altitude_m)) {
    throw std::invalid_argument("local tangent plane origin off the globe: latitude " +
                                std::to_string(origin.latitude_deg) + ", longitude " +
                                std::to_string(origin.longitude_deg));
  }
  origin_ecef_m_ = geodetic_to_ecef(origin);
  const double lat = deg_to_rad(origin.latitude_deg);
  const double lon = deg_to_rad(origin.longitude_deg);
  const double sl = std::sin(lat);
  const double cl = std::cos(lat);
  const double so = std::sin(lon);
  const double co = std::cos(lon);
  enu_from_ecef_ << -so, co, 0.0,  //
      -sl * co, -sl * so, cl,      //
      cl * co, cl * so, sl;
}

Eigen::Vector3d LocalTangentPlane::to_enu(const GeodeticPoint& position) const {
  return enu_from_ecef_ * (geodetic_to_ecef(position) - origin_ecef_m_);
}

GeodeticPoint LocalTangentPlane::to_geodetic(const Eigen::Vector3d& enu_m) const {
  return ecef_to_geodetic(origin_ecef_m_ + enu_from_ecef_.transpose() * enu_m);
}

}  // namespace laserslam

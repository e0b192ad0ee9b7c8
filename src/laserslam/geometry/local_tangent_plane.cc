#include "laserslam/geometry/local_tangent_plane.h"

#include <cmath>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

// WGS84 defining constants.
constexpr double kSemiMajorAxisM = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;
constexpr double kEccentricitySquared = kFlattening * (2.0 - kFlattening);

double prime_vertical_radius(double sin_latitude) {
  return kSemiMajorAxisM / std::sqrt(1.0 - kEccentricitySquared * sin_latitude * sin_latitude);
}

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& point) {
  const double latitude = deg_to_rad(point.latitude_deg);
  const double longitude = deg_to_rad(point.longitude_deg);
  const double n = prime_vertical_radius(std::sin(latitude));
  const double horizontal = (n + point.altitude_m) * std::cos(latitude);
  return {horizontal * std::cos(longitude), horizontal * std::sin(longitude),
          (n * (1.0 - kEccentricitySquared) + point.altitude_m) * std::sin(latitude)};
}

GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m) {
  // Fixed-point iteration on latitude (Heiskanen & Moritz); converges to 1e-12 rad within a few
  // rounds for any point near the Earth's surface.
  const double p = std::hypot(ecef_m.x(), ecef_m.y());
  double latitude = std::atan2(ecef_m.z(), p * (1.0 - kEccentricitySquared));
  double altitude = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double sin_latitude = std::sin(latitude);
    const double n = prime_vertical_radius(sin_latitude);
    altitude = p / std::cos(latitude) - n;
    const double next =
        std::atan2(ecef_m.z(), p * (1.0 - kEccentricitySquared * n / (n + altitude)));
    const bool converged = std::abs(next - latitude) < 1e-14;
    latitude = next;
    if (converged) break;
  }
  const double n = prime_vertical_radius(std::sin(latitude));
  altitude = p / std::cos(latitude) - n;
  return {rad_to_deg(latitude), rad_to_deg(std::atan2(ecef_m.y(), ecef_m.x())), altitude};
}

LocalTangentPlane::LocalTangentPlane(const GeodeticPoint& origin)
    : origin_(origin), origin_ecef_m_(geodetic_to_ecef(origin)) {
  const double latitude = deg_to_rad(origin.latitude_deg);
  const double longitude = deg_to_rad(origin.longitude_deg);
  const double sl = std::sin(latitude);
  const double cl = std::cos(latitude);
  const double so = std::sin(longitude);
  const double co = std::cos(longitude);
  ecef_to_enu_ << -so, co, 0.0,  //
      -sl * co, -sl * so, cl,    //
      cl * co, cl * so, sl;
}

Eigen::Vector3d LocalTangentPlane::to_enu(const GeodeticPoint& point) const {
  return ecef_to_enu_ * (geodetic_to_ecef(point) - origin_ecef_m_);
}

GeodeticPoint LocalTangentPlane::to_geodetic(const Eigen::Vector3d& enu_m) const {
  return ecef_to_geodetic(origin_ecef_m_ + ecef_to_enu_.transpose() * enu_m);
}

}  // namespace laserslam

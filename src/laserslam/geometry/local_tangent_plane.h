#pragma once

#include <Eigen/Core>

namespace laserslam {

// A position on the WGS84 ellipsoid: latitude/longitude in decimal degrees (north and east
// positive), height above the ellipsoid in metres.
struct GeodeticPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

// WGS84 defining constants (NIMA TR8350.2): semi-major axis and flattening.
inline constexpr double kWgs84SemiMajorAxisM = 6378137.0;
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;

// Earth-centred, earth-fixed Cartesian coordinates (m) of a geodetic position and back.
// ecef_to_geodetic iterates Bowring's latitude formula to below 1e-12 rad near the surface.
Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& position);
GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m);

// A local East-North-Up frame tangent to the ellipsoid at `origin`: x east, y north, z up (m).
// Over a lawn or a city block the frame is metric to well below a millimetre, so GPS fixes
// become map positions with it. Throws std::invalid_argument for an origin off the globe.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const GeodeticPoint& origin);

  const GeodeticPoint& origin() const { return origin_; }
  Eigen::Vector3d to_enu(const GeodeticPoint& position) const;
  GeodeticPoint to_geodetic(const Eigen::Vector3d& enu_m) const;

 private:
  GeodeticPoint origin_;
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d enu_from_ecef_;  // rows: east, north, up unit vectors in ECEF
};

}  // namespace laserslam

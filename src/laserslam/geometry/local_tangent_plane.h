#pragma once

#include <Eigen/Core>

namespace laserslam {

// A point on the WGS84 ellipsoid: latitude/longitude in decimal degrees (north, east positive),
// height above the ellipsoid in metres.
struct GeodeticPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

// WGS84 geodetic <-> Earth-centred Earth-fixed (ECEF) coordinates.
Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& point);
GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m);

// The local east-north-up (ENU) frame tangent to the WGS84 ellipsoid at an origin: x east,
// y north, z up, in metres. This is the metric map frame GPS fixes are expressed in (a lawn's
// map frame with x = east). Exact both ways (no flat-earth approximation), so a fix converted to
// ENU and back is the same fix to well below a millimetre anywhere within tens of kilometres.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const GeodeticPoint& origin);

  const GeodeticPoint& origin() const { return origin_; }
  Eigen::Vector3d to_enu(const GeodeticPoint& point) const;
  GeodeticPoint to_geodetic(const Eigen::Vector3d& enu_m) const;

 private:
  GeodeticPoint origin_;
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d ecef_to_enu_;  // rows: east, north, up unit vectors in ECEF
};

}  // namespace laserslam

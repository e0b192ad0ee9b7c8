#include "laserslam/geometry/local_tangent_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace laserslam {
namespace {

constexpr double kA = kWgs84SemiMajorAxisM;
constexpr double kB = kA * (1.0 - kWgs84Flattening);  // 6356752.314245 m

TEST(Geodetic, EcefOfReferencePointsOnTheEllipsoid) {
  const Eigen::Vector3d equator = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(equator.x(), kA, 1e-6);
  EXPECT_NEAR(equator.y(), 0.0, 1e-6);
  EXPECT_NEAR(equator.z(), 0.0, 1e-6);
  const Eigen::Vector3d east = geodetic_to_ecef({0.0, 90.0, 100.0});
  EXPECT_NEAR(east.y(), kA + 100.0, 1e-6);
  EXPECT_NEAR(east.x(), 0.0, 1e-6);
  const Eigen::Vector3d pole = geodetic_to_ecef({90.0, 0.0, 0.0});
  EXPECT_NEAR(pole.z(), 6356752.314245, 1e-5);
  EXPECT_NEAR(pole.z(), kB, 1e-6);
}

TEST(Geodetic, RoundTripThroughEcef) {
  for (const GeodeticPoint& p :
       {GeodeticPoint{48.137, 11.575, 519.0}, GeodeticPoint{-33.86, 151.21, 3.0},
        GeodeticPoint{89.9999, -45.0, 10.0}, GeodeticPoint{0.0, 179.999, -20.0}}) {
    const GeodeticPoint back = ecef_to_geodetic(geodetic_to_ecef(p));
    EXPECT_NEAR(back.latitude_deg, p.latitude_deg, 1e-11);
    EXPECT_NEAR(back.longitude_deg, p.longitude_deg, 1e-11);
    EXPECT_NEAR(back.altitude_m, p.altitude_m, 1e-6);
  }
}

TEST(LocalTangentPlane, OriginIsZeroAndAxesPointEastNorthUp) {
  const LocalTangentPlane plane({48.0, 11.0, 500.0});
  EXPECT_LT(plane.to_enu({48.0, 11.0, 500.0}).norm(), 1e-9);
  const Eigen::Vector3d up = plane.to_enu({48.0, 11.0, 510.0});
  EXPECT_NEAR(up.z(), 10.0, 1e-9);
  EXPECT_NEAR(up.head<2>().norm(), 0.0, 1e-9);
  const Eigen::Vector3d north = plane.to_enu({48.0001, 11.0, 500.0});
  EXPECT_GT(north.y(), 11.0);
  EXPECT_NEAR(north.x(), 0.0, 1e-9);
  const Eigen::Vector3d east = plane.to_enu({48.0, 11.0001, 500.0});
  EXPECT_GT(east.x(), 7.0);
  // The parallel curves north of the east axis by x² tan φ / 2N: 4.8 µm over 7.4 m at 48°.
  EXPECT_NEAR(east.y(), 0.5 * east.x() * east.x() * std::tan(48.0 * std::numbers::pi / 180.0) / kA,
              5e-7);
}

TEST(LocalTangentPlane, SmallStepsMatchTheEllipsoidsRadiiOfCurvature) {
  // Over metres, north = M·Δφ and east = N·cos φ·Δλ with the meridian radius M and the prime
  // vertical radius N of WGS84 at the origin's latitude.
  const double lat = 48.0 * std::numbers::pi / 180.0;
  const double e2 = kWgs84Flattening * (2.0 - kWgs84Flattening);
  const double w = std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  const double m = kA * (1.0 - e2) / (w * w * w);
  const double n = kA / w;
  const double step_deg = 1e-5;  // about a metre
  const double step_rad = step_deg * std::numbers::pi / 180.0;
  const LocalTangentPlane plane({48.0, 11.0, 0.0});
  EXPECT_NEAR(plane.to_enu({48.0 + step_deg, 11.0, 0.0}).y(), m * step_rad, 1e-6);
  EXPECT_NEAR(plane.to_enu({48.0, 11.0 + step_deg, 0.0}).x(), n * std::cos(lat) * step_rad, 1e-6);
}

TEST(LocalTangentPlane, ToGeodeticInvertsToEnuToWellBelowAMillimetre) {
  const LocalTangentPlane plane({52.52, 13.405, 34.0});
  for (const Eigen::Vector3d& enu :
       {Eigen::Vector3d(12.345, -67.89, 0.3), Eigen::Vector3d(-500.0, 250.0, -2.0),
        Eigen::Vector3d(0.001, 0.0, 0.0)}) {
    EXPECT_LT((plane.to_enu(plane.to_geodetic(enu)) - enu).norm(), 1e-7) << enu.transpose();
  }
}

TEST(LocalTangentPlane, RejectsAnOriginOffTheGlobe) {
  EXPECT_THROW(LocalTangentPlane({91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalTangentPlane({0.0, 181.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalTangentPlane({std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace laserslam

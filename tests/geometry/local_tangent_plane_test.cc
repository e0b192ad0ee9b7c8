#include "laserslam/geometry/local_tangent_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace laserslam {
namespace {

constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);

TEST(LocalTangentPlane, EquatorAndPoleInEcef) {
  EXPECT_TRUE(geodetic_to_ecef({0.0, 0.0, 0.0}).isApprox(Eigen::Vector3d(kA, 0, 0), 1e-12));
  EXPECT_TRUE(
      geodetic_to_ecef({0.0, 90.0, 100.0}).isApprox(Eigen::Vector3d(0, kA + 100.0, 0), 1e-12));
  // The pole lies on the semi-minor axis b = a (1 - f).
  const Eigen::Vector3d pole = geodetic_to_ecef({90.0, 0.0, 0.0});
  EXPECT_NEAR(pole.z(), kA * (1.0 - kF), 1e-6);
  EXPECT_NEAR(std::hypot(pole.x(), pole.y()), 0.0, 1e-6);
}

TEST(LocalTangentPlane, SmallStepsNorthAndEastFollowTheEllipsoidRadii) {
  const double latitude = 48.137;
  const LocalTangentPlane plane({latitude, 11.575, 520.0});
  const double phi = latitude * std::numbers::pi / 180.0;
  const double s2 = std::sin(phi) * std::sin(phi);
  const double meridian = kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s2, 1.5);  // M(φ)
  const double prime = kA / std::sqrt(1.0 - kE2 * s2);                       // N(φ)
  const double step_deg = 1e-5;
  const double step_rad = step_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d north = plane.to_enu({latitude + step_deg, 11.575, 520.0});
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), (meridian + 520.0) * step_rad, 1e-4);
  const Eigen::Vector3d east = plane.to_enu({latitude, 11.575 + step_deg, 520.0});
  EXPECT_NEAR(east.x(), (prime + 520.0) * std::cos(phi) * step_rad, 1e-4);
  EXPECT_NEAR(east.y(), 0.0, 1e-6);
  const Eigen::Vector3d up = plane.to_enu({latitude, 11.575, 530.0});
  EXPECT_TRUE(up.isApprox(Eigen::Vector3d(0, 0, 10), 1e-9));
}

TEST(LocalTangentPlane, RoundTripIsExactWellBelowAMillimetre) {
  const LocalTangentPlane plane({-33.9, 151.2, 40.0});
  for (const Eigen::Vector3d& enu :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(12.3, -45.6, 1.2),
        Eigen::Vector3d(-20000, 35000, -50), Eigen::Vector3d(1e5, 1e5, 300)}) {
    const GeodeticPoint point = plane.to_geodetic(enu);
    EXPECT_LT((plane.to_enu(point) - enu).norm(), 1e-6) << enu.transpose();
  }
  const GeodeticPoint origin = plane.to_geodetic(Eigen::Vector3d::Zero());
  EXPECT_NEAR(origin.latitude_deg, -33.9, 1e-11);
  EXPECT_NEAR(origin.longitude_deg, 151.2, 1e-11);
  EXPECT_NEAR(origin.altitude_m, 40.0, 1e-6);
}

}  // namespace
}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

namespace laserslam {

enum class LandmarkKind { kCorner, kPole };

inline constexpr std::array<std::pair<LandmarkKind, std::string_view>, 2> enum_names(LandmarkKind) {
  return {{{LandmarkKind::kCorner, "corner"}, {LandmarkKind::kPole, "pole"}}};
}

inline std::string_view kind_name(LandmarkKind kind) {
  return kind == LandmarkKind::kCorner ? "corner" : "pole";
}

// A point landmark seen in one scan, in the frame of the scan it came from (the laser frame as
// extracted; FastSLAM moves it to the base frame). The covariance is the 2x2 uncertainty of the
// position, the measurement noise R of the landmark EKF.
struct Landmark {
  LandmarkKind kind = LandmarkKind::kCorner;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 1e-4;
  // Corner: turning angle in rad (signed, + turns left along the scan); pole: fitted radius (m).
  double shape = 0.0;
  std::size_t beam = 0;  // beam nearest to the landmark, for plots and debugging
};

}  // namespace laserslam

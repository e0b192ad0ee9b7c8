#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// The rigid motion T of the plane (rotation and translation, no scale) that minimises
// Σ |reference_i - T · estimate_i|², in closed form (Horn 1987, Umeyama 1991, planar case):
// with centred points e_i, r_i, θ = atan2(Σ e_i × r_i, Σ e_i · r_i) and t = r̄ - R(θ) ē.
// nullopt when the sets differ in size or hold fewer than two points. When all points coincide
// the rotation is undetermined and 0 is returned for it.
std::optional<Pose2> align_rigid_2d(const std::vector<Eigen::Vector2d>& estimate,
                                    const std::vector<Eigen::Vector2d>& reference);

}  // namespace laserslam

#include "laserslam/matching/point_to_line_residual.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>

#include "laserslam/common/validate.h"

namespace laserslam {

void PointToLineOptions::validate() const {
  require_positive(gate_m, "gate_m");
  require_in_range(min_normal_cosine, -1.0, 1.0, "min_normal_cosine");
  require_positive(normal_radius_m, "normal_radius_m");
  require(max_normal_radius_m >= normal_radius_m, "max_normal_radius_m",
          "must be >= normal_radius_m");
  require_non_negative(blob_radius_m, "blob_radius_m");
  require_in_range(min_matched_fraction, 0.0, 1.0, "min_matched_fraction");
}

namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// The nearest map point within the gate whose normal is compatible with the scan point's
// (blobs only with blobs), or -1.
std::ptrdiff_t correspondence(const PointMap& map, const Eigen::Vector2d& q,
                              const Eigen::Vector2d& n_scan, const PointToLineOptions& o) {
  std::ptrdiff_t j_best = -1;
  double best_d2 = o.gate_m * o.gate_m;
  const bool scan_blob = OrientedPoints::is_blob(n_scan);
  map.index.for_neighbours(q, [&](std::size_t j) {
    const double d2 = (map.points.points[j] - q).squaredNorm();
    if (d2 > best_d2) return;
    const Eigen::Vector2d& n_map = map.points.normals[j];
    const bool map_blob = OrientedPoints::is_blob(n_map);
    if (map_blob != scan_blob || (map_blob && !o.match_blobs) ||
        (!map_blob && n_map.dot(n_scan) < o.min_normal_cosine)) {
      return;
    }
    best_d2 = d2;
    j_best = static_cast<std::ptrdiff_t>(j);
  });
  return j_best;
}

}  // namespace

PoseLinearization linearize_point_to_line(const PointMap& map, const OrientedPoints& scan,
                                          const Eigen::Vector3d& pose, double sigma_m,
                                          const PointToLineOptions& options) {
  const double w = 1.0 / (sigma_m * sigma_m);
  const Eigen::Rotation2Dd rotation(pose.z());
  PoseLinearization lin;
  const auto add = [&](const Eigen::Vector2d& axis, const Eigen::Vector2d& rotated,
                       const Eigen::Vector2d& d) {
    const Eigen::Vector3d jacobian(axis.x(), axis.y(), axis.dot(perp(rotated)));
    const double r = axis.dot(d);
    lin.hessian += w * jacobian * jacobian.transpose();
    lin.gradient += w * jacobian * r;
    lin.cost += 0.5 * w * r * r;
    lin.squared_error_m2 += r * r;
  };
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector2d rotated = rotation * scan.points[i];
    const Eigen::Vector2d q = rotated + pose.head<2>();
    const std::ptrdiff_t j_best = correspondence(map, q, rotation * scan.normals[i], options);
    if (j_best < 0) continue;
    ++lin.matched;
    const auto j = static_cast<std::size_t>(j_best);
    const Eigen::Vector2d d = q - map.points.points[j];
    if (!OrientedPoints::is_blob(map.points.normals[j])) {
      add(map.points.normals[j], rotated, d);
    } else {
      add(Eigen::Vector2d::UnitX(), rotated, d);
      add(Eigen::Vector2d::UnitY(), rotated, d);
    }
  }
  lin.score = static_cast<double>(lin.matched) /
              static_cast<double>(std::max<std::size_t>(scan.points.size(), 1));
  return lin;
}

}  // namespace laserslam

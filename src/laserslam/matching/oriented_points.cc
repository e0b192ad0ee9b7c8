#include "laserslam/matching/oriented_points.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>

#include "laserslam/matching/point_index.h"

namespace laserslam {
namespace {

// The unit normal of a line-like neighbourhood (PCA), or nullopt for a blob.
std::optional<Eigen::Vector2d> neighbourhood_normal(
    const std::vector<Eigen::Vector2d>& points,
    const std::vector<std::pair<double, std::size_t>>& near, std::size_t used) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < used; ++k) mean += points[near[k].second];
  mean /= static_cast<double>(used);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < used; ++k) {
    const Eigen::Vector2d d = points[near[k].second] - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  if (solver.eigenvalues()(0) >= 0.1 * solver.eigenvalues()(1)) return std::nullopt;
  return Eigen::Vector2d(solver.eigenvectors().col(0));
}

// The neighbourhood of point i in order of distance (ties by index): the points within
// `radius`, or the kNeighbours nearest within `max_radius` where fewer lie that near. A fine
// index finds the first (a dense cloud has hundreds of points within max_radius of each, and
// gathering and sorting them all was most of a lawn run); the coarse one only the sparse rest.
// Returns how many of `near` (a buffer reused across points, holding the sorted neighbourhood
// first) the neighbourhood has.
std::size_t nearest_neighbourhood(const std::vector<Eigen::Vector2d>& points, std::size_t i,
                                  const PointIndex& fine, double radius, const PointIndex& coarse,
                                  double max_radius,
                                  std::vector<std::pair<double, std::size_t>>& near) {
  constexpr std::size_t kNeighbours = 8;
  near.clear();
  const auto gather = [&](const PointIndex& index, double within) {
    index.for_neighbours(points[i], [&](std::size_t j) {
      const double d2 = (points[j] - points[i]).squaredNorm();
      if (d2 <= within * within) near.emplace_back(d2, j);
    });
  };
  gather(fine, radius);
  if (near.size() >= kNeighbours) {
    std::sort(near.begin(), near.end());
    return near.size();
  }
  near.clear();
  gather(coarse, max_radius);
  const std::size_t used = std::min(kNeighbours, near.size());
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(used), near.end());
  return used;
}

std::vector<Eigen::Vector2d> oriented_normals(const SensedPoints& set, double radius,
                                              double max_radius) {
  const PointIndex fine(set.points, radius);
  const PointIndex coarse(set.points, max_radius);
  std::vector<Eigen::Vector2d> normals(set.points.size(), Eigen::Vector2d::Zero());
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    const std::size_t used =
        nearest_neighbourhood(set.points, i, fine, radius, coarse, max_radius, near);
    if (used < 5) continue;
    const std::optional<Eigen::Vector2d> normal = neighbourhood_normal(set.points, near, used);
    if (!normal) continue;
    normals[i] = normal->dot(set.sensors[i] - set.points[i]) < 0.0 ? -*normal : *normal;
  }
  return normals;
}

}  // namespace

OrientedPoints orient_points(const SensedPoints& set, double normal_radius_m,
                             double max_normal_radius_m, double blob_radius_m) {
  OrientedPoints out{set.points, oriented_normals(set, normal_radius_m, max_normal_radius_m)};
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const Eigen::Vector2d ray = set.points[i] - set.sensors[i];
    if (OrientedPoints::is_blob(out.normals[i]) && ray.norm() > 1e-9) {
      out.points[i] += blob_radius_m / ray.norm() * ray;
    }
  }
  return out;
}

}  // namespace laserslam

#include "laserslam/landmarks/line_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace laserslam {

double LineFit::rms_m() const {
  return points > 0 ? std::sqrt(sum_squared_residuals_m2 / static_cast<double>(points)) : 0.0;
}

double LineFit::offset_variance(double noise_m) const {
  return noise_m * noise_m / static_cast<double>(points);
}

double LineFit::angle_variance(double noise_m) const {
  return spread_m2 > 0.0 ? noise_m * noise_m / spread_m2 : 1e6;
}

std::optional<LineFit> fit_line(const std::vector<Eigen::Vector2d>& points, std::size_t first,
                                std::size_t count) {
  if (count < 2 || first + count > points.size()) return std::nullopt;
  LineFit fit;
  fit.points = count;
  for (std::size_t i = first; i < first + count; ++i) fit.centroid += points[i];
  fit.centroid /= static_cast<double>(count);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i = first; i < first + count; ++i) {
    const Eigen::Vector2d d = points[i] - fit.centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  // Eigenvalues ascending: the smaller is the scatter across the line.
  fit.sum_squared_residuals_m2 = std::max(0.0, solver.eigenvalues()(0));
  fit.spread_m2 = solver.eigenvalues()(1);
  if (!(fit.spread_m2 > 1e-12)) return std::nullopt;
  fit.direction = solver.eigenvectors().col(1).normalized();
  fit.normal = {-fit.direction.y(), fit.direction.x()};
  return fit;
}

std::optional<LineIntersection> intersect(const LineFit& a, double noise_a_m, const LineFit& b,
                                          double noise_b_m) {
  // Line i: normal_i · p = ρ_i with ρ_i = normal_i · centroid_i. Perturbing its offset by δρ_i
  // and turning it by δφ_i about its centroid moves the crossing by A⁻¹ e_i (δρ_i + d_i·(c_i − p)
  // δφ_i), A = [n_aᵀ; n_bᵀ]; offset and direction errors are independent at the centroid.
  Eigen::Matrix2d normals;
  normals.row(0) = a.normal.transpose();
  normals.row(1) = b.normal.transpose();
  const double determinant = normals.determinant();
  if (std::abs(determinant) < 1e-3) return std::nullopt;  // within ~0.06° of parallel
  const Eigen::Matrix2d inverse = normals.inverse();
  LineIntersection result;
  result.point = inverse * Eigen::Vector2d(a.normal.dot(a.centroid), b.normal.dot(b.centroid));
  const auto add = [&](int row, const LineFit& line, double noise) {
    const Eigen::Vector2d column = inverse.col(row);
    const double lever = line.direction.dot(line.centroid - result.point);
    const double variance =
        line.offset_variance(noise) + lever * lever * line.angle_variance(noise);
    result.covariance += variance * column * column.transpose();
  };
  add(0, a, noise_a_m);
  add(1, b, noise_b_m);
  return result;
}

}  // namespace laserslam

#include "laserslam/matching/scan_matcher.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

// RMS distance of the points from the base: the lever arm that makes a rotation comparable
// with a translation when judging degeneracy.
double rotation_scale(const std::vector<Eigen::Vector2d>& points) {
  double sum = 0.0;
  for (const auto& p : points) sum += p.squaredNorm();
  return std::max(0.1,
                  std::sqrt(sum / static_cast<double>(std::max<std::size_t>(points.size(), 1))));
}

struct Eigen3 {
  Eigen::Matrix3d vectors;  // columns, in coordinates where theta is scaled by the lever arm
  Eigen::Vector3d values;
  Eigen::Matrix3d scale;  // diag(1, 1, 1 / lever arm): normalised -> (x, y, theta)
};

Eigen3 normalised_eigen(const Eigen::Matrix3d& hessian, double rotation_scale_m) {
  Eigen3 result;
  result.scale = Eigen::Vector3d(1.0, 1.0, 1.0 / rotation_scale_m).asDiagonal();
  const Eigen::Matrix3d normalised = result.scale.transpose() * hessian * result.scale;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(normalised);
  result.vectors = solver.eigenvectors();
  result.values = solver.eigenvalues();
  return result;
}

}  // namespace

void ScanMatcherOptions::validate() const {
  require_positive(sigma_m, "sigma_m");
  require_non_negative(outlier_weight, "outlier_weight");
  require(coarse_sigma_factor >= 1.0, "coarse_sigma_factor", "must be >= 1");
  require_in_range(max_iterations, 1, 1000, "max_iterations");
  require_non_negative(search_linear_window_m, "search_linear_window_m");
  require_in_range(search_angular_window_rad, 0.0, 3.15, "search_angular_window_rad");
  require_in_range(degeneracy_ratio, 0.0, 1.0, "degeneracy_ratio");
  require(min_points >= 3, "min_points", "must be >= 3");
}

namespace {
const ScanMatcherOptions& validated(const ScanMatcherOptions& options) {
  options.validate();
  return options;
}
}  // namespace

ScanMatcher::KernelTable::KernelTable(double sigma_m, double outlier_weight, bool to_surfaces)
    : surface(to_surfaces) {
  // Beyond 6 sigma e < 2e-8: every term is flat there.
  constexpr int kEntries = 2048;
  step_m = 6.0 * sigma_m / (kEntries - 1);
  inverse_step = 1.0 / step_m;
  for (int i = 0; i < kEntries; ++i) {
    const double d = i * step_m;
    const double e = std::exp(-0.5 * d * d / (sigma_m * sigma_m));
    cost.push_back(-std::log(e + outlier_weight));
    // IRLS weight of the robust cost rho(d) = -log(e + w): rho'(d) = weight · d.
    weight.push_back(e / (sigma_m * sigma_m * (e + outlier_weight)));
    likelihood.push_back(e);
  }
}

ScanMatcher::ScanMatcher(const ScanMatcherOptions& options)
    : options_(validated(options)),
      fine_(options.sigma_m, options.outlier_weight, true),
      coarse_(options.sigma_m * options.coarse_sigma_factor, options.outlier_weight, false) {}

double ScanMatcher::cost(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                         const Eigen::Vector3d& pose, const KernelTable& table) const {
  const double c = std::cos(pose.z());
  const double s = std::sin(pose.z());
  double total = 0.0;
  for (const auto& l : points) {
    const Eigen::Vector2d p(c * l.x() - s * l.y() + pose.x(), s * l.x() + c * l.y() + pose.y());
    const double d =
        table.surface ? field.sample_surface(p).distance_m : field.sample(p).distance_m;
    total += KernelTable::at(table.cost, d * table.inverse_step);
  }
  return total;
}

ScanMatcher::Linearization ScanMatcher::linearize(const DistanceField& field,
                                                  const std::vector<Eigen::Vector2d>& points,
                                                  const Eigen::Vector3d& pose,
                                                  const KernelTable& table) const {
  const double c = std::cos(pose.z());
  const double s = std::sin(pose.z());
  Linearization result;
  for (const auto& l : points) {
    const Eigen::Vector2d rotated(c * l.x() - s * l.y(), s * l.x() + c * l.y());
    const Eigen::Vector2d p = rotated + pose.head<2>();
    const DistanceField::Sample sample = table.surface ? field.sample_surface(p) : field.sample(p);
    const double d = sample.distance_m;
    const double index = d * table.inverse_step;
    result.cost += KernelTable::at(table.cost, index);
    result.score += KernelTable::at(table.likelihood, index);
    const double weight = KernelTable::at(table.weight, index);
    const Eigen::Vector3d jacobian(
        sample.gradient.x(), sample.gradient.y(),
        sample.gradient.x() * -rotated.y() + sample.gradient.y() * rotated.x());
    result.hessian.noalias() += weight * jacobian * jacobian.transpose();
    result.gradient.noalias() += weight * d * jacobian;
  }
  result.score /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  return result;
}

int ScanMatcher::refine(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                        Eigen::Vector3d& pose, const KernelTable& table, double rotation_scale_m,
                        double tolerance_m) const {
  int iterations = 0;
  for (; iterations < options_.max_iterations; ++iterations) {
    const Linearization lin = linearize(field, points, pose, table);
    const Eigen3 eigen = normalised_eigen(lin.hessian, rotation_scale_m);
    const double largest = eigen.values.maxCoeff();
    if (!(largest > 0.0)) break;
    // Newton step in the normalised coordinates, along well-constrained eigenvectors only.
    const Eigen::Vector3d gradient = eigen.scale.transpose() * lin.gradient;
    Eigen::Vector3d step_normalised = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      if (eigen.values[k] < options_.degeneracy_ratio * largest || eigen.values[k] <= 0.0) continue;
      const Eigen::Vector3d v = eigen.vectors.col(k);
      step_normalised -= v * (v.dot(gradient) / eigen.values[k]);
    }
    Eigen::Vector3d step = eigen.scale * step_normalised;
    // Backtracking: accept the first of step, step/2, ... that lowers the cost.
    bool accepted = false;
    for (int halving = 0; halving < 5 && !accepted; ++halving) {
      const Eigen::Vector3d candidate = pose + step;
      if (cost(field, points, candidate, table) < lin.cost) {
        pose = candidate;
        accepted = true;
      } else {
        step *= 0.5;
      }
    }
    if (!accepted) break;
    // Converged when no point moves by more than the tolerance.
    if (step.head<2>().norm() + std::abs(step.z()) * rotation_scale_m < tolerance_m) {
      ++iterations;
      break;
    }
  }
  return iterations;
}

Pose2 ScanMatcher::search(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                          const Pose2& initial, const SearchWindow& window) const {
  if (points.empty() || (window.linear_m <= 0.0 && window.angular_rad <= 0.0)) return initial;
  const double resolution = field.resolution_m();
  const double sigma = options_.sigma_m * options_.coarse_sigma_factor;
  // Single-precision values (the scores' sums depend on them), held as doubles for the adds.
  std::array<double, 256> likelihood{};
  for (int code = 0; code < 256; ++code) {
    const double d = field.distance_of_code(static_cast<DistanceField::Code>(code));
    likelihood[static_cast<std::size_t>(code)] =
        static_cast<float>(std::exp(-d * d / (2.0 * sigma * sigma)));
  }
  // A typical point moves by about one coarse kernel width per angular step.
  const double angular_step = std::min(0.05, sigma / (1.5 * rotation_scale(points)));
  const int angular_steps = static_cast<int>(std::ceil(window.angular_rad / angular_step));
  const int linear_steps = static_cast<int>(std::ceil(window.linear_m / resolution));
  const int side = 2 * linear_steps + 1;
  // The scores of one heading's translations, row by row (dy, then dx). Each point adds its
  // likelihood to every translation in turn, so each score sums the points in their order, as
  // a loop over the points per translation would, but reads the field a row at a time.
  std::vector<double> scores(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  double best_score = -1.0;
  Pose2 best = initial;
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double theta = initial.theta() + a * angular_step;
    const Pose2 rotated(initial.translation(), theta);
    const Eigen::Matrix2d rotation = rotated.rotation();  // once per heading, not per point
    std::fill(scores.begin(), scores.end(), 0.0);
    for (const Eigen::Vector2d& point : points) {
      const Cell cell = cell_of(rotated.translation() + rotation * point, resolution);
      double* score = scores.data();
      field.for_each_code_in(
          {cell.x - linear_steps, cell.y - linear_steps},
          {cell.x + linear_steps, cell.y + linear_steps},
          [&](const Cell&, DistanceField::Code code) { *score++ += likelihood[code]; });
    }
    const double* score_at = scores.data();
    for (int dy = -linear_steps; dy <= linear_steps; ++dy) {
      for (int dx = -linear_steps; dx <= linear_steps; ++dx) {
        const double score = *score_at++;
        // Prefer the smaller correction among equals, so that flat directions stay put.
        const double penalty = 1e-6 * (std::abs(dx) + std::abs(dy) + std::abs(a));
        if (score - penalty > best_score) {
          best_score = score - penalty;
          best = Pose2(initial.x() + dx * resolution, initial.y() + dy * resolution, theta);
        }
      }
    }
  }
  return best;
}

ScanMatch ScanMatcher::match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                             const Pose2& initial) const {
  return match(field, points, initial, window());
}

ScanMatch ScanMatcher::match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                             const Pose2& initial, const SearchWindow& window) const {
  ScanMatch result;
  result.pose = initial;
  result.points = points.size();
  if (points.size() < options_.min_points) return result;
  const double lever = rotation_scale(points);
  const Pose2 start = search(field, points, initial, window);
  Eigen::Vector3d pose(start.x(), start.y(), start.theta());
  if (options_.coarse_sigma_factor > 1.0) {
    result.iterations += refine(field, points, pose, coarse_, lever, 0.1 * options_.sigma_m);
  }
  result.iterations += refine(field, points, pose, fine_, lever, 0.01 * options_.sigma_m);
  Linearization lin = linearize(field, points, pose, fine_);
  Eigen3 eigen = normalised_eigen(lin.hessian, lever);
  double largest = std::max(eigen.values.maxCoeff(), 1e-300);
  // Early iterations, with the heading still off, can drift along a direction that turns out
  // degenerate at the solution: take back any motion along such directions.
  const Eigen::Vector3d start_vector(start.x(), start.y(), start.theta());
  Eigen::Vector3d moved = eigen.scale.inverse() * (pose - start_vector);
  bool projected = false;
  for (int k = 0; k < 3; ++k) {
    if (eigen.values[k] >= options_.degeneracy_ratio * largest) continue;
    const Eigen::Vector3d v = eigen.vectors.col(k);
    moved -= v * v.dot(moved);
    projected = true;
  }
  if (projected) {
    pose = start_vector + eigen.scale * moved;
    lin = linearize(field, points, pose, fine_);
    eigen = normalised_eigen(lin.hessian, lever);
    largest = std::max(eigen.values.maxCoeff(), 1e-300);
  }
  result.valid = true;
  result.pose = Pose2(pose.x(), pose.y(), pose.z());
  result.information = lin.hessian;
  result.log_likelihood = -lin.cost;
  result.score = lin.score;
  Eigen::Vector3d inverse_values;
  Eigen::Vector3d constrained_values;
  for (int k = 0; k < 3; ++k) {
    const bool degenerate = eigen.values[k] < options_.degeneracy_ratio * largest;
    if (degenerate) ++result.degenerate_directions;
    inverse_values[k] = 1.0 / std::max(eigen.values[k], 1e-12 * largest);
    constrained_values[k] = degenerate ? 0.0 : eigen.values[k];
  }
  const Eigen::Matrix3d unscale = eigen.scale.inverse();
  result.constrained_information = unscale.transpose() * eigen.vectors *
                                   constrained_values.asDiagonal() * eigen.vectors.transpose() *
                                   unscale;
  result.covariance = eigen.scale * eigen.vectors * inverse_values.asDiagonal() *
                      eigen.vectors.transpose() * eigen.scale.transpose();
  return result;
}

double ScanMatcher::log_likelihood(const DistanceField& field,
                                   const std::vector<Eigen::Vector2d>& points,
                                   const Pose2& pose) const {
  return -cost(field, points, {pose.x(), pose.y(), pose.theta()}, fine_);
}

}  // namespace laserslam

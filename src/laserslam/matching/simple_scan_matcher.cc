#include "laserslam/matching/simple_scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

// Weight of the prior in the coarse score (whose data term is the mean field value in [0, 1]):
// one sigma off costs 5% of a perfect match.
constexpr double kCoarsePriorWeight = 0.1;
constexpr std::size_t kCoarsePoints = 150;

// Gaussian likelihood field of the map points on a raster: exp(-d²/2σ²), d to the nearest point.
class LikelihoodField {
 public:
  LikelihoodField(const std::vector<Eigen::Vector2d>& points, double sigma_m)
      : resolution_(0.5 * sigma_m) {
    Eigen::Vector2d low = points.front();
    Eigen::Vector2d high = points.front();
    for (const auto& p : points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    const double margin = 3.0 * sigma_m;
    origin_ = low - Eigen::Vector2d::Constant(margin);
    width_ = static_cast<int>(std::ceil((high.x() - low.x() + 2 * margin) / resolution_)) + 1;
    height_ = static_cast<int>(std::ceil((high.y() - low.y() + 2 * margin) / resolution_)) + 1;
    values_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0F);
    const int reach = static_cast<int>(std::ceil(margin / resolution_));
    for (const auto& p : points) {
      const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
      const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
      for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
        for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
          const Eigen::Vector2d center = origin_ + resolution_ * Eigen::Vector2d(x + 0.5, y + 0.5);
          const double d2 = (center - p).squaredNorm();
          const auto value = static_cast<float>(std::exp(-0.5 * d2 / (sigma_m * sigma_m)));
          float& cell = values_[index(x, y)];
          cell = std::max(cell, value);
        }
      }
    }
  }

  double at(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
    const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
    return values_[index(x, y)];
  }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  double resolution_;
  Eigen::Vector2d origin_;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> values_;
};

// Map points in a hash grid with a local line normal each (PCA of the neighbours), for PL-ICP.
class NormalIndex {
 public:
  NormalIndex(const std::vector<Eigen::Vector2d>& points, double gate_m)
      : points_(points), cell_(gate_m) {
    for (std::size_t i = 0; i < points_.size(); ++i) buckets_[key(points_[i])].push_back(i);
    normals_.resize(points_.size(), Eigen::Vector2d::Zero());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      std::vector<std::size_t> near;
      for_neighbours(points_[i], [&](std::size_t j) {
        if ((points_[j] - points_[i]).squaredNorm() <= cell_ * cell_) near.push_back(j);
      });
      if (near.size() < 3) continue;
      for (const std::size_t j : near) mean += points_[j];
      mean /= static_cast<double>(near.size());
      Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
      for (const std::size_t j : near)
        scatter += (points_[j] - mean) * (points_[j] - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
      // Line-like neighbourhoods only; blobs keep a zero normal (point-to-point).
      if (solver.eigenvalues()(0) < 0.1 * solver.eigenvalues()(1))
        normals_[i] = solver.eigenvectors().col(0);
    }
  }

  // Index of the nearest map point within the gate, or -1.
  std::ptrdiff_t nearest(const Eigen::Vector2d& p) const {
    std::ptrdiff_t best = -1;
    double best_d2 = cell_ * cell_;
    for_neighbours(p, [&](std::size_t j) {
      const double d2 = (points_[j] - p).squaredNorm();
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = static_cast<std::ptrdiff_t>(j);
      }
    });
    return best;
  }
  const Eigen::Vector2d& point(std::size_t i) const { return points_[i]; }
  const Eigen::Vector2d& normal(std::size_t i) const { return normals_[i]; }

 private:
  std::int64_t key(const Eigen::Vector2d& p) const { return key(cell_x(p), cell_y(p)); }
  static std::int64_t key(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }
  std::int64_t cell_x(const Eigen::Vector2d& p) const {
    return static_cast<std::int64_t>(std::floor(p.x() / cell_));
  }
  std::int64_t cell_y(const Eigen::Vector2d& p) const {
    return static_cast<std::int64_t>(std::floor(p.y() / cell_));
  }
  template <typename F>
  void for_neighbours(const Eigen::Vector2d& p, F&& f) const {
    const std::int64_t cx = cell_x(p);
    const std::int64_t cy = cell_y(p);
    for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
      for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
        const auto it = buckets_.find(key(x, y));
        if (it == buckets_.end()) continue;
        for (const std::size_t j : it->second) f(j);
      }
    }
  }

  const std::vector<Eigen::Vector2d>& points_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
  std::vector<Eigen::Vector2d> normals_;
};

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

void SimpleScanMatcherOptions::validate() const {
  require_non_negative(search_radius_m, "search_radius_m");
  require_non_negative(search_angle_rad, "search_angle_rad");
  require_positive(coarse_step_m, "coarse_step_m");
  require_positive(coarse_angle_step_rad, "coarse_angle_step_rad");
  require(search_radius_m / coarse_step_m <= 500.0, "coarse_step_m",
          "too small for search_radius_m (more than 1000 steps across)");
  require(search_angle_rad / coarse_angle_step_rad <= 500.0, "coarse_angle_step_rad",
          "too small for search_angle_rad (more than 1000 steps across)");
  require_positive(field_sigma_m, "field_sigma_m");
  require_positive(prior_sigma_m, "prior_sigma_m");
  require_positive(prior_sigma_rad, "prior_sigma_rad");
  require_positive(icp_gate_m, "icp_gate_m");
  require_positive(range_noise_m, "range_noise_m");
  require_in_range(icp_iterations, 0, 1000, "icp_iterations");
  require_in_range(min_matched_fraction, 0.0, 1.0, "min_matched_fraction");
}

SimpleScanMatcher::SimpleScanMatcher(SimpleScanMatcherOptions options)
    : options_((options.validate(), options)) {}

ScanMatch SimpleScanMatcher::match(const std::vector<Eigen::Vector2d>& map_points,
                                   const std::vector<Eigen::Vector2d>& scan_points) const {
  ScanMatch result;
  if (map_points.empty() || scan_points.empty()) return result;
  const auto& o = options_;
  // Coarse: exhaustive search of the window on a decimated scan.
  const LikelihoodField field(map_points, o.field_sigma_m);
  std::vector<Eigen::Vector2d> coarse;
  const std::size_t stride = std::max<std::size_t>(1, scan_points.size() / kCoarsePoints);
  for (std::size_t i = 0; i < scan_points.size(); i += stride) coarse.push_back(scan_points[i]);
  const int steps_xy = static_cast<int>(std::floor(o.search_radius_m / o.coarse_step_m + 1e-9));
  const int steps_a =
      static_cast<int>(std::floor(o.search_angle_rad / o.coarse_angle_step_rad + 1e-9));
  double best_score = -1e300;
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> rotated(coarse.size());
  for (int ia = -steps_a; ia <= steps_a; ++ia) {
    const double angle = ia * o.coarse_angle_step_rad;
    const Eigen::Rotation2Dd rotation(angle);
    for (std::size_t i = 0; i < coarse.size(); ++i) rotated[i] = rotation * coarse[i];
    const double angle_cost = 0.5 * angle * angle / (o.prior_sigma_rad * o.prior_sigma_rad);
    for (int iy = -steps_xy; iy <= steps_xy; ++iy) {
      for (int ix = -steps_xy; ix <= steps_xy; ++ix) {
        const Eigen::Vector2d shift(ix * o.coarse_step_m, iy * o.coarse_step_m);
        double sum = 0.0;
        for (const auto& p : rotated) sum += field.at(p + shift);
        const double prior =
            0.5 * shift.squaredNorm() / (o.prior_sigma_m * o.prior_sigma_m) + angle_cost;
        const double score = sum / static_cast<double>(rotated.size()) - kCoarsePriorWeight * prior;
        if (score > best_score) {
          best_score = score;
          best = {shift.x(), shift.y(), angle};
        }
      }
    }
  }
  // Fine: Gauss-Newton PL-ICP from the coarse optimum, with the same Gaussian prior.
  const NormalIndex index(map_points, o.icp_gate_m);
  Eigen::Vector3d x = best;
  const double w_data = 1.0 / (o.range_noise_m * o.range_noise_m);
  const Eigen::Vector3d w_prior(1.0 / (o.prior_sigma_m * o.prior_sigma_m),
                                1.0 / (o.prior_sigma_m * o.prior_sigma_m),
                                1.0 / (o.prior_sigma_rad * o.prior_sigma_rad));
  std::size_t matched = 0;
  double squares = 0.0;
  for (int iteration = 0; iteration <= o.icp_iterations; ++iteration) {
    const Eigen::Rotation2Dd rotation(x.z());
    Eigen::Matrix3d h = w_prior.asDiagonal();
    Eigen::Vector3d g = w_prior.cwiseProduct(x);
    matched = 0;
    squares = 0.0;
    for (const auto& p : scan_points) {
      const Eigen::Vector2d rp = rotation * p;
      const Eigen::Vector2d q = rp + x.head<2>();
      const std::ptrdiff_t j = index.nearest(q);
      if (j < 0) continue;
      ++matched;
      const Eigen::Vector2d& n = index.normal(static_cast<std::size_t>(j));
      const Eigen::Vector2d d = q - index.point(static_cast<std::size_t>(j));
      const auto add = [&](const Eigen::Vector2d& axis) {
        const Eigen::Vector3d jac(axis.x(), axis.y(), axis.dot(perp(rp)));
        const double r = axis.dot(d);
        h += w_data * jac * jac.transpose();
        g += w_data * jac * r;
        squares += r * r;
      };
      if (n.squaredNorm() > 0.5) {
        add(n);
      } else {
        add(Eigen::Vector2d::UnitX());
        add(Eigen::Vector2d::UnitY());
      }
    }
    if (iteration == o.icp_iterations) break;
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    x += step;
    if (step.head<2>().norm() < 1e-6 && std::abs(step.z()) < 1e-7) break;
  }
  result.matched = matched;
  result.rms_m = matched > 0 ? std::sqrt(squares / static_cast<double>(matched)) : 0.0;
  result.accepted = matched >= o.min_matched_points &&
                    static_cast<double>(matched) >=
                        o.min_matched_fraction * static_cast<double>(scan_points.size());
  if (result.accepted) result.correction = Pose2(x.x(), x.y(), x.z());
  return result;
}

}  // namespace laserslam

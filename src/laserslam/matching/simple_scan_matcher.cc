#include "laserslam/matching/simple_scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

// Weight of the prior in the coarse score (whose data term is the mean field value in [0, 1]):
// one sigma off costs 5% of a perfect match.
constexpr double kCoarsePriorWeight = 0.1;
constexpr std::size_t kCoarsePoints = 150;
// Normal directions are binned in 45° sectors; a map point also serves the two sectors beside
// its own, so that normals up to about 67° apart can meet in the coarse search.
constexpr int kBins = 8;

// Gaussian likelihood field of a point set on a raster: exp(-d²/2σ²), d to the nearest point.
class LikelihoodField {
 public:
  LikelihoodField(const std::vector<Eigen::Vector2d>& points, double sigma_m,
                  const Eigen::Vector2d& low, const Eigen::Vector2d& high)
      : resolution_(0.75 * sigma_m) {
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

// Points in a hash grid of cell size `radius`, for neighbour queries.
class PointIndex {
 public:
  PointIndex(const std::vector<Eigen::Vector2d>& points, double radius)
      : points_(points), cell_(radius) {
    for (std::size_t i = 0; i < points_.size(); ++i) buckets_[key(points_[i])].push_back(i);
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

 private:
  std::int64_t key(const Eigen::Vector2d& p) const { return key(cell_x(p), cell_y(p)); }
  static std::int64_t key(std::int64_t x, std::int64_t y) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(x) << 32) ^ (y & 0xffffffff);
  }
  std::int64_t cell_x(const Eigen::Vector2d& p) const {
    return static_cast<std::int64_t>(std::floor(p.x() / cell_));
  }
  std::int64_t cell_y(const Eigen::Vector2d& p) const {
    return static_cast<std::int64_t>(std::floor(p.y() / cell_));
  }

  const std::vector<Eigen::Vector2d>& points_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

// Unit normals of line-like neighbourhoods (PCA), turned towards the sensor that saw the point;
// zero where the neighbourhood is a blob or too sparse.
std::vector<Eigen::Vector2d> oriented_normals(const SensedPoints& set, double radius,
                                              double max_radius) {
  // Neighbourhood: the points within `radius` when there are enough, else the nearest ones up
  // to `max_radius` (a far wall's points lie farther apart than a near one's).
  constexpr std::size_t kNeighbours = 8;
  const PointIndex index(set.points, max_radius);
  std::vector<Eigen::Vector2d> normals(set.points.size(), Eigen::Vector2d::Zero());
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    near.clear();
    index.for_neighbours(set.points[i], [&](std::size_t j) {
      const double d2 = (set.points[j] - set.points[i]).squaredNorm();
      if (d2 <= max_radius * max_radius) near.emplace_back(d2, j);
    });
    std::sort(near.begin(), near.end());
    std::size_t used = 0;
    while (used < near.size() && near[used].first <= radius * radius) ++used;
    if (used < kNeighbours) used = std::min(kNeighbours, near.size());
    if (used < 5) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < used; ++k) mean += set.points[near[k].second];
    mean /= static_cast<double>(used);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (std::size_t k = 0; k < used; ++k) {
      const Eigen::Vector2d d = set.points[near[k].second] - mean;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    if (solver.eigenvalues()(0) >= 0.1 * solver.eigenvalues()(1)) continue;
    Eigen::Vector2d normal = solver.eigenvectors().col(0);
    if (normal.dot(set.sensors[i] - set.points[i]) < 0.0) normal = -normal;
    normals[i] = normal;
  }
  return normals;
}

int bin_of(const Eigen::Vector2d& normal) {
  const double angle = std::atan2(normal.y(), normal.x());
  const int bin = static_cast<int>(std::lround(angle / (2.0 * std::numbers::pi / kBins)));
  return ((bin % kBins) + kBins) % kBins;
}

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
  require_positive(normal_radius_m, "normal_radius_m");
  require_non_negative(blob_radius_m, "blob_radius_m");
  require(max_normal_radius_m >= normal_radius_m, "max_normal_radius_m",
          "must be >= normal_radius_m");
  require_in_range(min_normal_cosine, -1.0, 1.0, "min_normal_cosine");
  require_positive(range_noise_m, "range_noise_m");
  require_in_range(icp_iterations, 0, 1000, "icp_iterations");
  require_in_range(min_matched_fraction, 0.0, 1.0, "min_matched_fraction");
}

SimpleScanMatcher::SimpleScanMatcher(SimpleScanMatcherOptions options)
    : options_((options.validate(), options)) {}

namespace {

// Both point sets with their oriented normals, blobs moved to their centres, and the options
// and prior mean the match runs with.
struct PreparedMatch {
  SimpleScanMatcherOptions o;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> map_normals;
  std::vector<Eigen::Vector2d> scan_normals;
  std::vector<Eigen::Vector2d> map_points;
  std::vector<Eigen::Vector2d> scan_points;
};

// Blobs (posts, trunks) stand for their centre: each point moved on along its beam by the
// blob radius, so that views from different sides meet.
std::vector<Eigen::Vector2d> centred(const SensedPoints& set,
                                     const std::vector<Eigen::Vector2d>& normals,
                                     double blob_radius_m) {
  std::vector<Eigen::Vector2d> points = set.points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d ray = set.points[i] - set.sensors[i];
    if (normals[i].squaredNorm() < 0.5 && ray.norm() > 1e-9) {
      points[i] += blob_radius_m / ray.norm() * ray;
    }
  }
  return points;
}

PreparedMatch prepare(const SensedPoints& map, const SensedPoints& scan, SimpleScanMatcherOptions o,
                      const std::optional<MatchPrior>& prior) {
  PreparedMatch p;
  if (prior) {
    o.prior_sigma_m = prior->sigma_m;
    o.prior_sigma_rad = prior->sigma_rad;
    o.search_radius_m = std::min(o.search_radius_m, 3.0 * prior->sigma_m);
    o.search_angle_rad = std::min(o.search_angle_rad, 3.0 * prior->sigma_rad);
    p.mean = {prior->mean.x(), prior->mean.y(), prior->mean.theta()};
  }
  p.o = o;
  p.map_normals = oriented_normals(map, o.normal_radius_m, o.max_normal_radius_m);
  p.scan_normals = oriented_normals(scan, o.normal_radius_m, o.max_normal_radius_m);
  p.map_points = centred(map, p.map_normals, o.blob_radius_m);
  p.scan_points = centred(scan, p.scan_normals, o.blob_radius_m);
  return p;
}

// A likelihood field per normal direction bin (each map point in its bin and both neighbours),
// and the last one of the blobs.
std::vector<LikelihoodField> normal_fields(const PreparedMatch& p) {
  Eigen::Vector2d low = p.map_points.front();
  Eigen::Vector2d high = p.map_points.front();
  for (const auto& point : p.map_points) {
    low = low.cwiseMin(point);
    high = high.cwiseMax(point);
  }
  std::array<std::vector<Eigen::Vector2d>, kBins + 1> binned;
  for (std::size_t i = 0; i < p.map_points.size(); ++i) {
    if (p.map_normals[i].squaredNorm() < 0.5) {
      binned[kBins].push_back(p.map_points[i]);
      continue;
    }
    const int b = bin_of(p.map_normals[i]);
    for (const int d : {-1, 0, 1}) {
      binned[static_cast<std::size_t>((b + d + kBins) % kBins)].push_back(p.map_points[i]);
    }
  }
  std::vector<LikelihoodField> fields;
  fields.reserve(kBins + 1);
  for (const auto& points : binned) fields.emplace_back(points, p.o.field_sigma_m, low, high);
  return fields;
}

// Coarse: exhaustive search of the window on a decimated scan, each point scored in the field
// of the map points whose normals face its way (blobs in the field of blobs).
Eigen::Vector3d coarse_search(const PreparedMatch& p) {
  const SimpleScanMatcherOptions& o = p.o;
  const std::vector<LikelihoodField> fields = normal_fields(p);
  std::vector<std::size_t> coarse;
  const std::size_t stride = std::max<std::size_t>(1, p.scan_points.size() / kCoarsePoints);
  for (std::size_t i = 0; i < p.scan_points.size(); i += stride) {
    if (o.match_blobs || p.scan_normals[i].squaredNorm() > 0.5) coarse.push_back(i);
  }
  const int steps_xy = static_cast<int>(std::floor(o.search_radius_m / o.coarse_step_m + 1e-9));
  const int steps_a =
      static_cast<int>(std::floor(o.search_angle_rad / o.coarse_angle_step_rad + 1e-9));
  double best_score = -1e300;
  Eigen::Vector3d best = p.mean;
  std::vector<Eigen::Vector2d> rotated(coarse.size());
  std::vector<const LikelihoodField*> field_of(coarse.size());
  for (int ia = -steps_a; ia <= steps_a && !coarse.empty(); ++ia) {
    const double angle = p.mean.z() + ia * o.coarse_angle_step_rad;
    const Eigen::Rotation2Dd rotation(angle);
    for (std::size_t k = 0; k < coarse.size(); ++k) {
      const std::size_t i = coarse[k];
      rotated[k] = rotation * p.scan_points[i];
      const bool blob = p.scan_normals[i].squaredNorm() < 0.5;
      field_of[k] =
          &fields[blob ? kBins : static_cast<std::size_t>(bin_of(rotation * p.scan_normals[i]))];
    }
    const double da = angle - p.mean.z();
    const double angle_cost = 0.5 * da * da / (o.prior_sigma_rad * o.prior_sigma_rad);
    for (int iy = -steps_xy; iy <= steps_xy; ++iy) {
      for (int ix = -steps_xy; ix <= steps_xy; ++ix) {
        const Eigen::Vector2d offset(ix * o.coarse_step_m, iy * o.coarse_step_m);
        const Eigen::Vector2d shift = p.mean.head<2>() + offset;
        double sum = 0.0;
        for (std::size_t k = 0; k < rotated.size(); ++k) sum += field_of[k]->at(rotated[k] + shift);
        const double prior_cost =
            0.5 * offset.squaredNorm() / (o.prior_sigma_m * o.prior_sigma_m) + angle_cost;
        const double score =
            sum / static_cast<double>(rotated.size()) - kCoarsePriorWeight * prior_cost;
        if (score > best_score) {
          best_score = score;
          best = {shift.x(), shift.y(), angle};
        }
      }
    }
  }
  return best;
}

// The nearest map point within the gate whose normal is compatible with the scan point's
// (blobs only with blobs), or -1.
std::ptrdiff_t correspondence(const PreparedMatch& p, const PointIndex& index,
                              const Eigen::Vector2d& q, const Eigen::Vector2d& n_scan) {
  const SimpleScanMatcherOptions& o = p.o;
  std::ptrdiff_t j_best = -1;
  double best_d2 = o.icp_gate_m * o.icp_gate_m;
  index.for_neighbours(q, [&](std::size_t j) {
    const double d2 = (p.map_points[j] - q).squaredNorm();
    if (d2 > best_d2) return;
    const Eigen::Vector2d& n_map = p.map_normals[j];
    const bool map_blob = n_map.squaredNorm() < 0.5;
    const bool scan_blob = n_scan.squaredNorm() < 0.5;
    if (map_blob != scan_blob || (map_blob && !o.match_blobs) ||
        (!map_blob && n_map.dot(n_scan) < o.min_normal_cosine)) {
      return;
    }
    best_d2 = d2;
    j_best = static_cast<std::ptrdiff_t>(j);
  });
  return j_best;
}

// One Gauss-Newton linearisation of the point-to-line (point-to-point for blobs) residuals at x.
struct IcpSystem {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // data term only
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // with the prior's gradient
  std::size_t matched = 0;
  double squares = 0.0;
};

// `g_start`: the prior's gradient, which the data terms are added to.
IcpSystem linearize(const PreparedMatch& p, const PointIndex& index, const Eigen::Vector3d& x,
                    const Eigen::Vector3d& g_start) {
  const double w_data = 1.0 / (p.o.range_noise_m * p.o.range_noise_m);
  const Eigen::Rotation2Dd rotation(x.z());
  IcpSystem system;
  system.g = g_start;
  for (std::size_t i = 0; i < p.scan_points.size(); ++i) {
    const Eigen::Vector2d rp = rotation * p.scan_points[i];
    const Eigen::Vector2d q = rp + x.head<2>();
    const std::ptrdiff_t j_best = correspondence(p, index, q, rotation * p.scan_normals[i]);
    if (j_best < 0) continue;
    ++system.matched;
    const auto j = static_cast<std::size_t>(j_best);
    const Eigen::Vector2d d = q - p.map_points[j];
    const auto add = [&](const Eigen::Vector2d& axis) {
      const Eigen::Vector3d jac(axis.x(), axis.y(), axis.dot(perp(rp)));
      const double r = axis.dot(d);
      system.h += w_data * jac * jac.transpose();
      system.g += w_data * jac * r;
      system.squares += r * r;
    };
    if (p.map_normals[j].squaredNorm() > 0.5) {
      add(p.map_normals[j]);
    } else {
      add(Eigen::Vector2d::UnitX());
      add(Eigen::Vector2d::UnitY());
    }
  }
  return system;
}

}  // namespace

PointScanMatch SimpleScanMatcher::match(const SensedPoints& map, const SensedPoints& scan,
                                        const std::optional<MatchPrior>& prior) const {
  PointScanMatch result;
  if (map.points.empty() || scan.points.empty()) return result;
  const PreparedMatch p = prepare(map, scan, options_, prior);
  const SimpleScanMatcherOptions& o = p.o;
  const Eigen::Vector3d best = coarse_search(p);
  // Fine: Gauss-Newton PL-ICP from the coarse optimum, with the same Gaussian prior.
  const PointIndex index(p.map_points, o.icp_gate_m);
  Eigen::Vector3d x = best;
  const Eigen::Vector3d w_prior(1.0 / (o.prior_sigma_m * o.prior_sigma_m),
                                1.0 / (o.prior_sigma_m * o.prior_sigma_m),
                                1.0 / (o.prior_sigma_rad * o.prior_sigma_rad));
  IcpSystem system;
  for (int iteration = 0; iteration <= o.icp_iterations; ++iteration) {
    system = linearize(p, index, x, w_prior.cwiseProduct(x - p.mean));
    result.information = system.h;
    if (iteration == o.icp_iterations) break;
    const Eigen::Matrix3d h = system.h + Eigen::Matrix3d(w_prior.asDiagonal());
    const Eigen::Vector3d step = -h.ldlt().solve(system.g);
    const Eigen::Vector3d before = x;
    x += step;
    // Local refinement only (see the header): clamp to the trust region about the coarse optimum.
    const double reach = 1.5 * o.coarse_step_m;
    const Eigen::Vector2d moved = x.head<2>() - best.head<2>();
    if (moved.norm() > reach) x.head<2>() = best.head<2>() + reach / moved.norm() * moved;
    x.z() = std::clamp(x.z(), best.z() - 1.5 * o.coarse_angle_step_rad,
                       best.z() + 1.5 * o.coarse_angle_step_rad);
    if ((x - before).head<2>().norm() < 1e-6 && std::abs(x.z() - before.z()) < 1e-7) break;
  }
  result.matched = system.matched;
  result.rms_m =
      system.matched > 0 ? std::sqrt(system.squares / static_cast<double>(system.matched)) : 0.0;
  result.accepted = system.matched >= o.min_matched_points &&
                    static_cast<double>(system.matched) >=
                        o.min_matched_fraction * static_cast<double>(p.scan_points.size());
  if (result.accepted) {
    result.correction = Pose2(x.x(), x.y(), x.z());
  } else {
    result.information.setZero();
  }
  return result;
}

}  // namespace laserslam

#include "laserslam/matching/scan_matcher.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/matching/match_information.h"
#include "laserslam/matching/normal_likelihood_fields.h"

namespace laserslam {
namespace {

// Weight of the prior in the search's score (a sum over points of likelihoods in [0, 1]): one
// sigma off costs 5% of a perfect match.
constexpr double kSearchPriorWeight = 0.1;

const ScanMatcherOptions& validated(const ScanMatcherOptions& options) {
  options.validate();
  return options;
}

Eigen::Vector3d vector_of(const Pose2& pose) { return {pose.x(), pose.y(), pose.theta()}; }

// The search's penalty: the prior's, and among equals the smaller correction, so that flat
// directions stay put.
double search_penalty(const LatticeOffset& offset, const SearchLattice& lattice,
                      const Pose2& initial, const std::optional<PosePrior>& prior,
                      std::size_t points) {
  const double tie_break = 1e-6 * (std::abs(offset.dx) + std::abs(offset.dy) + std::abs(offset.da));
  if (!prior) return tie_break;
  const Eigen::Vector3d pose(initial.x() + offset.dx * lattice.linear_step_m,
                             initial.y() + offset.dy * lattice.linear_step_m,
                             initial.theta() + offset.da * lattice.angular_step_rad);
  return tie_break + kSearchPriorWeight * static_cast<double>(points) * prior->cost(pose);
}

// The window, at most three prior sigmas.
SearchWindow within_prior(const SearchWindow& window, const std::optional<PosePrior>& prior) {
  if (!prior) return window;
  return {std::min(window.linear_m, 3.0 * prior->sigma_m),
          std::min(window.angular_rad, 3.0 * prior->sigma_rad)};
}

}  // namespace

void ScanMatcherOptions::validate() const {
  require_positive(sigma_m, "sigma_m");
  require_non_negative(outlier_weight, "outlier_weight");
  require(coarse_sigma_factor >= 1.0, "coarse_sigma_factor", "must be >= 1");
  require_in_range(max_iterations, 1, 1000, "max_iterations");
  require_non_negative(search_linear_window_m, "search_linear_window_m");
  require_in_range(search_angular_window_rad, 0.0, 3.15, "search_angular_window_rad");
  require_non_negative(search_linear_step_m, "search_linear_step_m");
  require_non_negative(search_angular_step_rad, "search_angular_step_rad");
  require(search_linear_step_m == 0.0 || search_linear_window_m / search_linear_step_m <= 500.0,
          "search_linear_step_m", "too small for search_linear_window_m (over 1000 steps across)");
  require(search_angular_step_rad == 0.0 ||
              search_angular_window_rad / search_angular_step_rad <= 500.0,
          "search_angular_step_rad",
          "too small for search_angular_window_rad (over 1000 steps across)");
  require_in_range(degeneracy_ratio, 0.0, 1.0, "degeneracy_ratio");
  require(min_points >= 3, "min_points", "must be >= 3");
  require_non_negative(prior_sigma_m, "prior_sigma_m");
  require_non_negative(prior_sigma_rad, "prior_sigma_rad");
  require((prior_sigma_m > 0.0) == (prior_sigma_rad > 0.0), "prior_sigma_rad",
          "must be set together with prior_sigma_m");
  require_non_negative(refine_reach_steps, "refine_reach_steps");
  point_to_line.validate();
}

ScanMatcher::ScanMatcher(const ScanMatcherOptions& options)
    : options_(validated(options)),
      fine_(options.sigma_m, options.outlier_weight, true),
      coarse_(options.sigma_m * options.coarse_sigma_factor, options.outlier_weight, false) {}

std::optional<PosePrior> ScanMatcher::prior_at(const Pose2& initial,
                                               const std::optional<PosePrior>& given) const {
  if (given) return given;
  if (options_.prior_sigma_m <= 0.0) return std::nullopt;
  return PosePrior{initial, options_.prior_sigma_m, options_.prior_sigma_rad};
}

SearchLattice ScanMatcher::lattice(const SearchWindow& window, double cell_m,
                                   double lever_m) const {
  SearchLattice l;
  l.linear_step_m = options_.search_linear_step_m > 0.0 ? options_.search_linear_step_m : cell_m;
  // A typical point moves by about one search kernel width per angular step.
  const double sigma = options_.sigma_m * options_.coarse_sigma_factor;
  l.angular_step_rad = options_.search_angular_step_rad > 0.0
                           ? options_.search_angular_step_rad
                           : std::min(0.05, sigma / (1.5 * lever_m));
  l.linear_steps = static_cast<int>(std::ceil(window.linear_m / l.linear_step_m));
  l.angular_steps = static_cast<int>(std::ceil(window.angular_rad / l.angular_step_rad));
  return l;
}

PoseRefinementOptions ScanMatcher::refinement(const std::optional<PosePrior>& prior,
                                              const Eigen::Vector3d& start,
                                              const SearchLattice& lattice,
                                              double tolerance_m) const {
  PoseRefinementOptions r;
  r.max_iterations = options_.max_iterations;
  r.degeneracy_ratio = options_.degeneracy_ratio;
  r.tolerance_m = tolerance_m;
  r.prior = prior;
  if (options_.refine_reach_steps > 0.0) {
    r.trust_region = TrustRegion{start, options_.refine_reach_steps * lattice.linear_step_m,
                                 options_.refine_reach_steps * lattice.angular_step_rad};
  }
  return r;
}

ScanMatch ScanMatcher::assess(const LinearizeAt& linearize, const Eigen::Vector3d& start,
                              const RefinedPose& refined, double lever_m,
                              const std::optional<PosePrior>& prior) const {
  Eigen::Vector3d pose = refined.pose;
  PoseLinearization lin = linearize(pose);
  const auto with_prior = [&](const PoseLinearization& l) {
    PoseLinearization total = l;
    if (prior) prior->add_to(total, pose);
    return total.hessian;
  };
  if (const auto back = without_degenerate_motion(start, pose, with_prior(lin), lever_m,
                                                  options_.degeneracy_ratio)) {
    pose = *back;
    lin = linearize(pose);
  }
  const MatchInformation information =
      match_information(lin.hessian, lever_m, options_.degeneracy_ratio);
  ScanMatch result;
  result.valid = true;
  result.pose = Pose2(pose.x(), pose.y(), pose.z());
  result.information = information.information;
  result.covariance = information.covariance;
  result.constrained_information = information.constrained_information;
  result.degenerate_directions = information.degenerate_directions;
  result.log_likelihood = -lin.cost;
  result.score = lin.score;
  result.matched = lin.matched;
  result.rms_m =
      std::sqrt(lin.squared_error_m2 / static_cast<double>(std::max<std::size_t>(lin.matched, 1)));
  result.iterations = refined.iterations;
  return result;
}

Pose2 ScanMatcher::search(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                          const Pose2& initial, const SearchWindow& window) const {
  const std::optional<PosePrior> prior = prior_at(initial, std::nullopt);
  return search_field(
      field, points, initial,
      lattice(within_prior(window, prior), field.resolution_m(), rotation_scale(points)), prior);
}

Pose2 ScanMatcher::search_field(const DistanceField& field,
                                const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                const SearchLattice& lattice,
                                const std::optional<PosePrior>& prior) const {
  if (points.empty() || (lattice.linear_steps == 0 && lattice.angular_steps == 0)) return initial;
  const double sigma = options_.sigma_m * options_.coarse_sigma_factor;
  // Single-precision values (the scores' sums depend on them), held as doubles for the adds.
  std::array<double, 256> likelihood{};
  for (int code = 0; code < 256; ++code) {
    const double d = field.distance_of_code(static_cast<DistanceField::Code>(code));
    likelihood[static_cast<std::size_t>(code)] =
        static_cast<float>(std::exp(-d * d / (2.0 * sigma * sigma)));
  }
  const double resolution = field.resolution_m();
  const int steps = lattice.linear_steps;
  // Each point adds its likelihood to every translation in turn, so each score sums the points
  // in their order, as a loop over the points per translation would, but reads the field a row
  // at a time. Lattice steps other than the field's cell read the cell of each pose instead.
  const bool on_cells = lattice.linear_step_m == resolution;
  const auto score_heading = [&](double theta, std::vector<double>& scores) {
    const Pose2 rotated(initial.translation(), theta);
    const Eigen::Matrix2d rotation = rotated.rotation();  // once per heading, not per point
    for (const Eigen::Vector2d& point : points) {
      const Eigen::Vector2d p = rotated.translation() + rotation * point;
      double* score = scores.data();
      if (!on_cells) {
        for (int dy = -steps; dy <= steps; ++dy)
          for (int dx = -steps; dx <= steps; ++dx)
            *score++ += likelihood[field.code(
                cell_of(p + lattice.linear_step_m * Eigen::Vector2d(dx, dy), resolution))];
        continue;
      }
      const Cell cell = cell_of(p, resolution);
      field.for_each_code_in(
          {cell.x - steps, cell.y - steps}, {cell.x + steps, cell.y + steps},
          [&](const Cell&, DistanceField::Code code) { *score++ += likelihood[code]; });
    }
  };
  return exhaustive_search(initial, lattice, score_heading, [&](const LatticeOffset& offset) {
    return search_penalty(offset, lattice, initial, prior, points.size());
  });
}

Pose2 ScanMatcher::search_points(const OrientedPoints& map, const OrientedPoints& scan,
                                 const Pose2& initial, const SearchLattice& lattice,
                                 const std::optional<PosePrior>& prior) const {
  const NormalLikelihoodFields fields(map, options_.sigma_m * options_.coarse_sigma_factor);
  std::vector<std::size_t> scored;
  const std::size_t stride =
      options_.search_max_points > 0
          ? std::max<std::size_t>(1, scan.points.size() / options_.search_max_points)
          : 1;
  for (std::size_t i = 0; i < scan.points.size(); i += stride) {
    if (options_.point_to_line.match_blobs || !OrientedPoints::is_blob(scan.normals[i])) {
      scored.push_back(i);
    }
  }
  if (scored.empty()) return initial;
  const int steps = lattice.linear_steps;
  std::vector<Eigen::Vector2d> placed(scored.size());
  std::vector<std::size_t> field_of(scored.size());
  const auto score_heading = [&](double theta, std::vector<double>& scores) {
    const Eigen::Rotation2Dd rotation(theta);
    for (std::size_t k = 0; k < scored.size(); ++k) {
      placed[k] = rotation * scan.points[scored[k]] + initial.translation();
      field_of[k] = fields.field_of(rotation * scan.normals[scored[k]]);
    }
    double* score = scores.data();
    for (int dy = -steps; dy <= steps; ++dy) {
      for (int dx = -steps; dx <= steps; ++dx) {
        const Eigen::Vector2d shift = lattice.linear_step_m * Eigen::Vector2d(dx, dy);
        double sum = 0.0;
        for (std::size_t k = 0; k < placed.size(); ++k) {
          sum += fields.at(field_of[k], placed[k] + shift);
        }
        *score++ = sum;
      }
    }
  };
  return exhaustive_search(initial, lattice, score_heading, [&](const LatticeOffset& offset) {
    return search_penalty(offset, lattice, initial, prior, scored.size());
  });
}

ScanMatch ScanMatcher::match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                             const Pose2& initial) const {
  return match(field, points, initial, window());
}

ScanMatch ScanMatcher::match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                             const Pose2& initial, const SearchWindow& window) const {
  ScanMatch invalid;
  invalid.pose = initial;
  invalid.points = points.size();
  if (points.size() < options_.min_points) return invalid;
  const double lever = rotation_scale(points);
  const std::optional<PosePrior> prior = prior_at(initial, std::nullopt);
  const SearchLattice l = lattice(within_prior(window, prior), field.resolution_m(), lever);
  const Eigen::Vector3d start = vector_of(search_field(field, points, initial, l, prior));
  RefinedPose refined{start, 0};
  if (options_.coarse_sigma_factor > 1.0) {
    refined = refine_pose(
        [&](const Eigen::Vector3d& x) { return linearize_end_points(field, points, x, coarse_); },
        [&](const Eigen::Vector3d& x) { return end_point_cost(field, points, x, coarse_); }, start,
        lever, refinement(prior, start, l, 0.1 * options_.sigma_m));
  }
  const LinearizeAt fine = [&](const Eigen::Vector3d& x) {
    return linearize_end_points(field, points, x, fine_);
  };
  const RefinedPose fine_refined = refine_pose(
      fine, [&](const Eigen::Vector3d& x) { return end_point_cost(field, points, x, fine_); },
      refined.pose, lever, refinement(prior, start, l, 0.01 * options_.sigma_m));
  ScanMatch result = assess(
      fine, start, {fine_refined.pose, refined.iterations + fine_refined.iterations}, lever, prior);
  result.points = points.size();
  return result;
}

ScanMatch ScanMatcher::match(const SensedPoints& map, const SensedPoints& scan,
                             const std::optional<PosePrior>& given_prior) const {
  const Pose2 initial = given_prior ? given_prior->mean : Pose2();
  ScanMatch invalid;
  invalid.pose = initial;
  invalid.points = scan.points.size();
  if (map.points.empty() || scan.points.empty()) return invalid;
  const PointToLineOptions& o = options_.point_to_line;
  const PointMap target(
      orient_points(map, o.normal_radius_m, o.max_normal_radius_m, o.blob_radius_m), o.gate_m);
  const OrientedPoints points =
      orient_points(scan, o.normal_radius_m, o.max_normal_radius_m, o.blob_radius_m);
  const double lever = rotation_scale(points.points);
  const std::optional<PosePrior> prior = prior_at(initial, given_prior);
  const SearchLattice l = lattice(within_prior(window(), prior),
                                  options_.sigma_m * options_.coarse_sigma_factor, lever);
  const Eigen::Vector3d start = vector_of(search_points(target.points, points, initial, l, prior));
  const LinearizeAt linearize = [&](const Eigen::Vector3d& x) {
    return linearize_point_to_line(target, points, x, options_.sigma_m, o);
  };
  // ICP associates anew at every pose: its costs at two poses do not compare, no line search.
  PoseRefinementOptions r = refinement(prior, start, l, 0.01 * options_.sigma_m);
  r.line_search = false;
  ScanMatch result =
      assess(linearize, start, refine_pose(linearize, {}, start, lever, r), lever, prior);
  result.points = points.points.size();
  result.valid = result.matched >= options_.min_points &&
                 static_cast<double>(result.matched) >=
                     o.min_matched_fraction * static_cast<double>(points.points.size());
  if (!result.valid) {
    invalid.matched = result.matched;
    return invalid;
  }
  return result;
}

double ScanMatcher::log_likelihood(const DistanceField& field,
                                   const std::vector<Eigen::Vector2d>& points,
                                   const Pose2& pose) const {
  return -end_point_cost(field, points, vector_of(pose), fine_);
}

}  // namespace laserslam

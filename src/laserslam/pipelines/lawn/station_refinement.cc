#include "laserslam/pipelines/lawn/station_refinement.h"

#include <Eigen/Dense>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// The station's points moved by its correction (about its centre).
SensedPoints corrected(const StationPoints& station, const Eigen::Vector3d& d) {
  const Eigen::Rotation2Dd rotation(d.z());
  const auto move = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    return rotation * (p - station.center) + station.center + d.head<2>();
  };
  SensedPoints out;
  out.points.reserve(station.points.points.size());
  out.sensors.reserve(station.points.sensors.size());
  for (const auto& p : station.points.points) out.points.push_back(move(p));
  for (const auto& s : station.points.sensors) out.sensors.push_back(move(s));
  return out;
}

SensedPoints shifted(const SensedPoints& set, const Eigen::Vector2d& origin) {
  SensedPoints out = set;
  for (auto& p : out.points) p -= origin;
  for (auto& s : out.sensors) s -= origin;
  return out;
}

// One accepted pair match as a constraint on the increments Δ_i, Δ_j: r = A (Δ_i, Δ_j) - c.
struct PairConstraint {
  std::size_t i;
  std::size_t j;
  Eigen::Matrix<double, 3, 6> a;
  Eigen::Vector3d c;
  Eigen::Matrix3d information;
};

struct PairMatches {
  std::vector<PairConstraint> pairs;
  std::vector<std::size_t> matched;  // accepted pairs per station
  std::size_t tried = 0;
};

// The stations' points and centres at their current corrections.
struct CorrectedStations {
  std::vector<SensedPoints> points;
  std::vector<Eigen::Vector2d> centers;
};

CorrectedStations at_corrections(const std::vector<StationPoints>& stations,
                                 const std::vector<Eigen::Vector3d>& total) {
  CorrectedStations out{std::vector<SensedPoints>(stations.size()),
                        std::vector<Eigen::Vector2d>(stations.size())};
  for (std::size_t s = 0; s < stations.size(); ++s) {
    out.points[s] = corrected(stations[s], total[s]);
    out.centers[s] = stations[s].center + total[s].head<2>();
  }
  return out;
}

// Every pair of stations within max_pair_distance_m matched (scan j against scan i, both about
// c_j); r = [t_j - t_i - θ_i perp(c_j - c_i) - t_c; θ_j - θ_i - θ_c] for an accepted one.
PairMatches match_pairs(const std::vector<StationPoints>& stations, const CorrectedStations& at,
                        const ScanMatcher& matcher, const StationRefinementOptions& options) {
  const std::size_t n = stations.size();
  PairMatches out{{}, std::vector<std::size_t>(n, 0), 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (at.points[i].points.empty()) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d between = at.centers[j] - at.centers[i];
      if (at.points[j].points.empty() || between.norm() > options.max_pair_distance_m) continue;
      ++out.tried;
      const double sigma_m = std::hypot(stations[i].sigma_m, stations[j].sigma_m);
      const double sigma_rad = std::hypot(stations[i].sigma_rad, stations[j].sigma_rad);
      const ScanMatch match =
          matcher.match(shifted(at.points[i], at.centers[j]), shifted(at.points[j], at.centers[j]),
                        PosePrior{Pose2(), sigma_m, sigma_rad});
      if (!match.valid) continue;
      ++out.matched[i];
      ++out.matched[j];
      // A = [-I, -perp(c_j - c_i), I, 0; 0, -1, 0, 1] over (Δ_i, Δ_j).
      Eigen::Matrix<double, 3, 6> a = Eigen::Matrix<double, 3, 6>::Zero();
      a.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
      a.block<2, 1>(0, 2) = -perp(between);
      a.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
      const Eigen::Vector3d c(match.pose.x(), match.pose.y(), match.pose.theta());
      out.pairs.push_back({i, j, a, c, options.information_scale * match.information});
    }
  }
  return out;
}

// Normal equations H Δ = b of the increments (3 per station) with the GPS priors on total + Δ.
struct NormalEquations {
  Eigen::MatrixXd h;
  Eigen::VectorXd b;
};

NormalEquations gps_priors(const std::vector<StationPoints>& stations,
                           const std::vector<Eigen::Vector3d>& total) {
  const auto size = static_cast<Eigen::Index>(3 * stations.size());
  NormalEquations e{Eigen::MatrixXd::Zero(size, size), Eigen::VectorXd::Zero(size)};
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const Eigen::Vector3d w(1.0 / (stations[s].sigma_m * stations[s].sigma_m),
                            1.0 / (stations[s].sigma_m * stations[s].sigma_m),
                            1.0 / (stations[s].sigma_rad * stations[s].sigma_rad));
    const auto k = static_cast<Eigen::Index>(3 * s);
    e.h.block<3, 3>(k, k) += Eigen::Matrix3d(w.asDiagonal());
    e.b.segment<3>(k) -= w.cwiseProduct(total[s]);
  }
  return e;
}

void add_pair(NormalEquations& e, const PairConstraint& pair, double weight) {
  const Eigen::Matrix3d information = weight * pair.information;
  const Eigen::Matrix<double, 6, 6> hh = pair.a.transpose() * information * pair.a;
  const Eigen::Matrix<double, 6, 1> bb = pair.a.transpose() * information * pair.c;
  const auto ki = static_cast<Eigen::Index>(3 * pair.i);
  const auto kj = static_cast<Eigen::Index>(3 * pair.j);
  e.h.block<3, 3>(ki, ki) += hh.block<3, 3>(0, 0);
  e.h.block<3, 3>(ki, kj) += hh.block<3, 3>(0, 3);
  e.h.block<3, 3>(kj, ki) += hh.block<3, 3>(3, 0);
  e.h.block<3, 3>(kj, kj) += hh.block<3, 3>(3, 3);
  e.b.segment<3>(ki) += bb.head<3>();
  e.b.segment<3>(kj) += bb.tail<3>();
}

// The increments: least squares over priors and pairs. With robust_pair_m set, a pair whose
// constraint disagrees with the solution by that much (translation) counts half (Cauchy,
// iteratively reweighted): a wrong match outvoted.
Eigen::VectorXd solve_increments(const NormalEquations& priors,
                                 const std::vector<PairConstraint>& pairs,
                                 const StationRefinementOptions& options) {
  std::vector<double> weight(pairs.size(), 1.0);
  Eigen::VectorXd delta;
  const int solves = options.robust_pair_m > 0.0 ? 8 : 1;
  for (int solve = 0; solve < solves; ++solve) {
    NormalEquations e = priors;
    for (std::size_t p = 0; p < pairs.size(); ++p) add_pair(e, pairs[p], weight[p]);
    delta = e.h.ldlt().solve(e.b);
    for (std::size_t p = 0; p < pairs.size() && solves > 1; ++p) {
      Eigen::Matrix<double, 6, 1> x;
      x << delta.segment<3>(static_cast<Eigen::Index>(3 * pairs[p].i)),
          delta.segment<3>(static_cast<Eigen::Index>(3 * pairs[p].j));
      const Eigen::Vector3d r = pairs[p].a * x - pairs[p].c;
      const double u = r.head<2>().norm() / options.robust_pair_m;
      weight[p] = 1.0 / (1.0 + u * u);
    }
  }
  return delta;
}

}  // namespace

ScanMatcherOptions station_matcher_options() {
  ScanMatcherOptions o;
  o.sigma_m = 0.01;             // range noise of a point-to-line residual
  o.coarse_sigma_factor = 5.0;  // the search's likelihood fields: 5 cm
  o.max_iterations = 20;
  o.search_linear_window_m = 1.0;
  o.search_angular_window_rad = 0.04;
  o.search_linear_step_m = 0.04;
  o.search_angular_step_rad = 0.01;
  o.search_max_points = 150;
  // The GPS prior constrains every direction; the scene's open ones move towards its mean.
  o.degeneracy_ratio = 0.0;
  o.min_points = 30;
  o.prior_sigma_m = 0.5;
  o.prior_sigma_rad = 0.02;
  o.refine_reach_steps = 1.5;
  return o;
}

void StationRefinementOptions::validate() const {
  require_in_range(iterations, 1, 50, "iterations");
  require_positive(max_pair_distance_m, "max_pair_distance_m");
  require_in_range(information_scale, 1e-6, 1.0, "information_scale");
  require_non_negative(robust_pair_m, "robust_pair_m");
}

StationRefinement refine_stations(const std::vector<StationPoints>& stations,
                                  const ScanMatcher& matcher,
                                  const StationRefinementOptions& options) {
  options.validate();
  StationRefinement result;
  std::vector<Eigen::Vector3d> total(stations.size(), Eigen::Vector3d::Zero());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const PairMatches matches =
        match_pairs(stations, at_corrections(stations, total), matcher, options);
    result.pairs_tried += matches.tried;
    result.pairs_accepted += matches.pairs.size();
    const Eigen::VectorXd delta =
        solve_increments(gps_priors(stations, total), matches.pairs, options);
    for (std::size_t s = 0; s < stations.size(); ++s)
      total[s] += delta.segment<3>(static_cast<Eigen::Index>(3 * s));
    result.matched_pairs = matches.matched;
  }
  result.corrections.reserve(stations.size());
  for (const auto& d : total) result.corrections.emplace_back(d.x(), d.y(), d.z());
  return result;
}

}  // namespace laserslam

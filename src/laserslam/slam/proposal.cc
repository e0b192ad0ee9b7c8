#include "laserslam/slam/proposal.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

Eigen::Vector3d difference(const Pose2& a, const Pose2& b) {  // a − b, angle wrapped
  return {a.x() - b.x(), a.y() - b.y(), normalize_angle(a.theta() - b.theta())};
}

Pose2 offset(const Pose2& base, const Eigen::Vector3d& delta) {
  return {base.x() + delta.x(), base.y() + delta.y(), base.theta() + delta.z()};
}

}  // namespace

void ProposalOptions::validate() const {
  require_in_range(likelihood_gain, 1e-6, 10.0, "likelihood_gain");
  require_in_range(lattice_spread, 0.1, 10.0, "lattice_spread");
  require_in_range(min_match_score, 0.0, 1.0, "min_match_score");
}

Proposal::Proposal(const ProposalOptions& options, const ScanMatcher& matcher)
    : options_(options), matcher_(&matcher) {
  options_.validate();
}

Pose2 sample_gaussian(const Pose2& mean, const Eigen::Matrix3d& covariance, Rng& rng) {
  Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  Eigen::Matrix3d factor;
  if (llt.info() == Eigen::Success) {
    factor = llt.matrixL();
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    factor = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  const double n0 = standard_normal(rng);
  const double n1 = standard_normal(rng);
  const double n2 = standard_normal(rng);
  return offset(mean, factor * Eigen::Vector3d(n0, n1, n2));
}

ProposalDraw Proposal::classic(const DistanceField& field,
                               const std::vector<Eigen::Vector2d>& points, const Pose2& previous,
                               const Pose2& motion, const MotionModel& motion_model,
                               Rng& rng) const {
  ProposalDraw draw;
  draw.pose = motion_model.sample(previous, motion, rng);
  // A draw from the prior weighted by its likelihood is a one-sample estimate of the same η.
  draw.log_weight = options_.likelihood_gain * matcher_->log_likelihood(field, points, draw.pose);
  return draw;
}

namespace {

// The moments of τ = likelihood × prior over the 27 points of `lattice` around `centre`
// (Grisetti et al. 2007, eqs. 19-21), relative to `centre`, with their normaliser η and the
// log τ the values were scaled by.
struct LatticeFit {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double eta = 0.0;
  double max_log_tau = -1e300;
};

template <typename LogLikelihood>
LatticeFit fit_lattice(const LogLikelihood& log_likelihood, const PoseGaussian& prior,
                       const Pose2& centre, const Eigen::Matrix3d& lattice) {
  const Eigen::Matrix3d prior_information = prior.covariance.inverse();
  const double prior_log_normaliser =
      -0.5 * std::log(std::pow(2.0 * std::numbers::pi, 3) * prior.covariance.determinant());
  std::array<Pose2, 27> samples;
  std::array<double, 27> log_tau{};
  LatticeFit fit;
  for (int j = 0; j < 27; ++j) {
    const Eigen::Vector3d k(static_cast<double>(j % 3 - 1), static_cast<double>((j / 3) % 3 - 1),
                            static_cast<double>(j / 9 - 1));
    samples[static_cast<std::size_t>(j)] = offset(centre, lattice * k);
    const Eigen::Vector3d from_prior = difference(samples[static_cast<std::size_t>(j)], prior.mean);
    const double log_prior =
        prior_log_normaliser - 0.5 * from_prior.dot(prior_information * from_prior);
    const double value = log_likelihood(samples[static_cast<std::size_t>(j)]) + log_prior;
    log_tau[static_cast<std::size_t>(j)] = value;
    fit.max_log_tau = std::max(fit.max_log_tau, value);
  }
  std::array<double, 27> tau{};
  for (std::size_t j = 0; j < 27; ++j) {
    tau[j] = std::exp(log_tau[j] - fit.max_log_tau);
    fit.eta += tau[j];
    fit.mean += tau[j] * difference(samples[j], centre);
  }
  fit.mean /= fit.eta;
  for (std::size_t j = 0; j < 27; ++j) {
    const Eigen::Vector3d d = difference(samples[j], centre) - fit.mean;
    fit.covariance += tau[j] * d * d.transpose();
  }
  fit.covariance /= fit.eta;
  return fit;
}

}  // namespace

ProposalDraw Proposal::draw(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& previous, const PoseGaussian& prior, const Pose2& motion,
                            const MotionModel& motion_model, const Pose2& initial_guess,
                            Rng& rng) const {
  if (!options_.improved) return classic(field, points, previous, motion, motion_model, rng);
  ScanMatch match = matcher_->match(field, points, initial_guess);
  if (!match.valid || match.score < options_.min_match_score) {
    ProposalDraw draw = classic(field, points, previous, motion, motion_model, rng);
    draw.match = std::move(match);
    return draw;
  }
  const double gain = options_.likelihood_gain;
  const Eigen::Matrix3d prior_information = prior.covariance.inverse();
  // Laplace approximation of likelihood × prior around the scan-match mode: where to sample.
  const Eigen::Matrix3d likelihood_information = gain * match.constrained_information;
  const Eigen::Matrix3d expected_covariance =
      (likelihood_information + prior_information).inverse();
  const Pose2 centre = offset(
      match.pose, expected_covariance * prior_information * difference(prior.mean, match.pose));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(expected_covariance);
  const Eigen::Matrix3d lattice =
      eigen.eigenvectors() *
      (options_.lattice_spread * eigen.eigenvalues().cwiseMax(1e-12).cwiseSqrt()).asDiagonal();

  const LatticeFit fit = fit_lattice(
      [&](const Pose2& pose) { return gain * matcher_->log_likelihood(field, points, pose); },
      prior, centre, lattice);
  const double max_log_tau = fit.max_log_tau;
  const double eta = fit.eta;
  const Eigen::Vector3d mean = fit.mean;
  Eigen::Matrix3d covariance = fit.covariance;
  // A lattice too coarse for a sharp peak leaves (almost) all mass on one point.
  if (Eigen::LLT<Eigen::Matrix3d>(covariance).info() != Eigen::Success ||
      covariance.determinant() < 1e-6 * expected_covariance.determinant()) {
    covariance = expected_covariance;
  }
  ProposalDraw draw;
  draw.from_scan_match = true;
  draw.pose = sample_gaussian(offset(centre, mean), covariance, rng);
  draw.log_weight = max_log_tau + std::log(eta) + std::log(std::abs(lattice.determinant()));
  draw.match = std::move(match);
  return draw;
}

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/matching/scan_matcher.h"
#include "laserslam/slam/motion_model.h"

namespace laserslam {

struct ProposalOptions {
  // The improved proposal of Grisetti et al. 2007; false: sample the motion model and weight by
  // the scan likelihood (the classic proposal, for comparison).
  bool improved = true;
  // Exponent on the scan likelihood. Neighbouring beams are not independent, so the product of
  // their likelihoods is far too confident; GMapping tempers its weights by 1 / (ogain · N).
  double likelihood_gain = 0.2;
  // The 3×3×3 sample lattice spans ±lattice_spread standard deviations of the expected
  // proposal along each of its axes (√3: the 3-point Gauss-Hermite nodes).
  double lattice_spread = 1.7320508075688772;
  // Matches scoring below this (mean end-point likelihood in [0, 1]) are not trusted; the
  // particle then falls back to the classic proposal.
  double min_match_score = 0.1;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("improved", improved);
    v("likelihood_gain", likelihood_gain);
    v("lattice_spread", lattice_spread);
    v("min_match_score", min_match_score);
  }
  void validate() const;
};

struct ProposalDraw {
  Pose2 pose;
  double log_weight = 0.0;  // log of the importance weight factor (η, or the likelihood)
  bool from_scan_match = false;
  ScanMatch match;
};

// Draws a particle's new pose given its map and the motion prior, and returns the weight
// factor.
//
// Improved proposal (Grisetti, Stachniss, Burgard 2007, "Improved techniques for grid mapping
// with Rao-Blackwellized particle filters", Sec. IV): find the mode of the scan likelihood by
// scan matching from `initial_guess` (the prior mean, or better), evaluate τ(x_j) = p(z | m,
// x_j)·p(x_j | x', u) at sample points x_j around it, and take
//   μ = Σ x_j τ_j / η,   Σ = Σ τ_j (x_j − μ)(x_j − μ)ᵀ / η,   η = Σ τ_j,
// draw the pose from N(μ, Σ) and multiply the weight by η. GMapping samples a fixed ±1 cm,
// ±0.3° cube; we lay the 3×3×3 lattice along the axes of the Laplace approximation of the
// same product (likelihood information from the matcher plus the prior), so that it stretches
// along a corridor where the likelihood is flat and the prior alone bounds the pose. η is then
// the lattice sum times the lattice cell volume |det B| (a proper quadrature, comparable
// between particles whose lattices differ).
class Proposal {
 public:
  Proposal(const ProposalOptions& options, const ScanMatcher& matcher);

  ProposalDraw draw(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& previous, const PoseGaussian& prior, const Pose2& motion,
                    const MotionModel& motion_model, const Pose2& initial_guess, Rng& rng) const;

  const ProposalOptions& options() const { return options_; }

 private:
  ProposalDraw classic(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                       const Pose2& previous, const Pose2& motion, const MotionModel& motion_model,
                       Rng& rng) const;

  ProposalOptions options_;
  const ScanMatcher* matcher_;
};

// Draw from N(mean, covariance) in (x, y, theta).
Pose2 sample_gaussian(const Pose2& mean, const Eigen::Matrix3d& covariance, Rng& rng);

}  // namespace laserslam

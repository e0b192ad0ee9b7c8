#include "laserslam/slam/proposal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/scan_points.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::ScanGeometry;
using testing::SyntheticWorld;

// A map of the office loop built from exact poses, and a scan from a known pose in it.
struct Scene {
  OccupancyGrid grid;
  DistanceField field{0.05, {}};
  Pose2 truth{5.3, 1.05, 0.05};
  std::vector<Eigen::Vector2d> points;

  Scene() {
    const SyntheticWorld world = SyntheticWorld::office_loop();
    const ScanGeometry geometry;
    const ScanInserter inserter;
    for (const Pose2& pose : {Pose2(4.0, 1.0, 0.0), Pose2(5.0, 1.1, 0.1), Pose2(6.0, 0.9, -0.1)}) {
      const LaserScan scan = world.scan(pose, geometry, 0.01, 3, 0.0);
      field.update(inserter.insert_tracking(make_range_data(scan, pose, {}), grid,
                                            field.occupied_value(), field.free_value()));
    }
    points = scan_points(world.scan(truth, geometry, 0.01, 4, 0.0), {});
  }
};

// Log of the prior density N(mean, covariance) at `pose`.
double log_prior(const PoseGaussian& prior, const Pose2& pose) {
  const Eigen::Vector3d d(pose.x() - prior.mean.x(), pose.y() - prior.mean.y(),
                          normalize_angle(pose.theta() - prior.mean.theta()));
  return -0.5 * d.dot(prior.covariance.inverse() * d) -
         0.5 * std::log(std::pow(2.0 * M_PI, 3) * prior.covariance.determinant());
}

TEST(Proposal, DrawsAroundTheScanMatchModeNotThePriorMean) {
  const Scene scene;
  const ScanMatcher matcher;
  const Proposal proposal({}, matcher);
  const MotionModel motion_model;
  // Odometry says 0.5 m forward but the robot went 0.56 m, 2 cm sideways and turned 1.5° more.
  const Pose2 previous = scene.truth * Pose2(0.56, 0.02, deg_to_rad(1.5)).inverse();
  const Pose2 motion(0.5, 0.0, 0.0);
  const PoseGaussian prior = motion_model.predict(previous, motion);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    Rng rng = make_rng(11, static_cast<std::uint64_t>(i));
    const ProposalDraw draw = proposal.draw(scene.field, scene.points, previous, prior, motion,
                                            motion_model, prior.mean, rng);
    ASSERT_TRUE(draw.from_scan_match);
    const Eigen::Vector3d d(draw.pose.x() - scene.truth.x(), draw.pose.y() - scene.truth.y(),
                            normalize_angle(draw.pose.theta() - scene.truth.theta()));
    sum += d;
    sum_squares += d.cwiseAbs2();
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d spread = (sum_squares / n - mean.cwiseAbs2()).cwiseSqrt();
  // The prior mean is 6 cm off the truth; the draws centre near the scan-match mode (the
  // tempered likelihood, gain 0.2, still leaves the prior some pull).
  const double prior_error = (prior.mean.translation() - scene.truth.translation()).norm();
  EXPECT_GT(prior_error, 0.06);
  EXPECT_LT(mean.head<2>().norm(), 0.35 * prior_error);
  EXPECT_LT(std::abs(mean.z()), deg_to_rad(0.3));
  // ... and are tighter than the prior, in heading by far: the scan decides.
  EXPECT_LT(spread.x(), 0.6 * std::sqrt(prior.covariance(0, 0)));
  EXPECT_LT(spread.y(), 0.8 * std::sqrt(prior.covariance(1, 1)));
  EXPECT_LT(spread.z(), 0.1 * std::sqrt(prior.covariance(2, 2)));
  EXPECT_GT(spread.head<2>().minCoeff(), 1e-4) << "a distribution, not a point";
}

TEST(Proposal, WeightIsTheNormaliserOfLikelihoodTimesPrior) {
  // η = ∫ p(z | m, x)^gain · p(x | x', u) dx (Grisetti et al. 2007, eq. 18, with the tempered
  // likelihood), computed here by brute force on a fine lattice around the mode.
  const Scene scene;
  const ScanMatcher matcher;
  const ProposalOptions options;
  const Proposal proposal(options, matcher);
  const MotionModel motion_model;
  const Pose2 previous = scene.truth * Pose2(-0.5, 0.0, 0.0);
  const PoseGaussian prior = motion_model.predict(previous, Pose2(0.48, 0.01, 0.01));
  Rng rng = make_rng(3, 0);
  const ProposalDraw draw = proposal.draw(scene.field, scene.points, previous, prior,
                                          Pose2(0.48, 0.01, 0.01), motion_model, prior.mean, rng);
  ASSERT_TRUE(draw.from_scan_match);
  const double step_m = 0.005;
  const double step_rad = deg_to_rad(0.1);
  double max_log = -1e300;
  std::vector<double> values;
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      for (int k = -12; k <= 12; ++k) {
        const Pose2 x(draw.match.pose.x() + i * step_m, draw.match.pose.y() + j * step_m,
                      draw.match.pose.theta() + k * step_rad);
        values.push_back(options.likelihood_gain *
                             matcher.log_likelihood(scene.field, scene.points, x) +
                         log_prior(prior, x));
        max_log = std::max(max_log, values.back());
      }
    }
  }
  double sum = 0.0;
  for (const double value : values) sum += std::exp(value - max_log);
  const double log_eta = max_log + std::log(sum * step_m * step_m * step_rad);
  // Exact up to the 27-point quadrature of the proposal: within 30 % of η.
  EXPECT_NEAR(draw.log_weight, log_eta, 0.3);
}

TEST(Proposal, ParticleWhosePriorDisagreesWithTheScanWeighsLess) {
  const Scene scene;
  const ScanMatcher matcher;
  const Proposal proposal({}, matcher);
  const MotionModel motion_model;
  const Pose2 previous = scene.truth * Pose2(-0.5, 0.0, 0.0);
  const Pose2 motion(0.5, 0.0, 0.0);
  Rng rng = make_rng(5, 0);
  const ProposalDraw agrees =
      proposal.draw(scene.field, scene.points, previous, motion_model.predict(previous, motion),
                    motion, motion_model, scene.truth, rng);
  // Another particle believes it started 15 cm to the side: its prior is far from the mode.
  const Pose2 beside = previous * Pose2(0.0, 0.15, 0.0);
  const ProposalDraw disagrees =
      proposal.draw(scene.field, scene.points, beside, motion_model.predict(beside, motion), motion,
                    motion_model, scene.truth, rng);
  EXPECT_LT(disagrees.log_weight, agrees.log_weight - 2.0);
}

TEST(Proposal, UntrustedMatchFallsBackToTheMotionModel) {
  const Scene scene;
  const ScanMatcher matcher;
  const Proposal proposal({}, matcher);
  const MotionModel motion_model;
  // Far outside the mapped area: nothing to match against.
  const Pose2 previous(60.0, 60.0, 0.0);
  Rng rng = make_rng(9, 0);
  const ProposalDraw draw = proposal.draw(
      scene.field, scene.points, previous, motion_model.predict(previous, Pose2(0.5, 0.0, 0.0)),
      Pose2(0.5, 0.0, 0.0), motion_model, previous * Pose2(0.5, 0.0, 0.0), rng);
  EXPECT_FALSE(draw.from_scan_match);
  EXPECT_LT((draw.pose.translation() - Eigen::Vector2d(60.5, 60.0)).norm(), 0.3);
}

TEST(Proposal, InAFeaturelessCorridorTheMotionPriorBoundsTheAxis) {
  // Along a corridor the scan says nothing: draws must spread as the odometry prior does there
  // (not collapse onto wall-quantisation noise), and stay tight across it.
  const SyntheticWorld world = SyntheticWorld::corridor(60.0, 2.05);
  ScanGeometry geometry;
  geometry.range_max_m = 8.0;
  OccupancyGrid grid;
  DistanceField field(0.05, {});
  const ScanInserter inserter;
  for (int i = 0; i <= 80; ++i) {  // the walls mapped densely, nothing else in reach
    const Pose2 pose(-9.5 + 0.25 * i, 0.1 * std::sin(i), 0.05 * std::cos(i));
    const LaserScan scan =
        world.scan(pose, geometry, 0.01, 100 + static_cast<std::uint64_t>(i), 0.0);
    field.update(inserter.insert_tracking(make_range_data(scan, pose, {}), grid,
                                          field.occupied_value(), field.free_value()));
  }
  const Pose2 truth(0.5, 0.1, 0.02);
  const auto points = scan_points(world.scan(truth, geometry, 0.01, 11, 0.0), {});
  const ScanMatcher matcher;
  const Proposal proposal({}, matcher);
  const MotionModel motion_model;
  const Pose2 previous = truth * Pose2(-0.5, 0.0, 0.0);
  const Pose2 motion(0.5, 0.0, 0.0);
  const PoseGaussian prior = motion_model.predict(previous, motion);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    Rng rng = make_rng(21, static_cast<std::uint64_t>(i));
    const ProposalDraw draw =
        proposal.draw(field, points, previous, prior, motion, motion_model, prior.mean, rng);
    ASSERT_TRUE(draw.from_scan_match);
    ASSERT_EQ(draw.match.degenerate_directions, 1);
    const Eigen::Vector3d d(draw.pose.x() - truth.x(), draw.pose.y() - truth.y(),
                            normalize_angle(draw.pose.theta() - truth.theta()));
    sum += d;
    sum_squares += d.cwiseAbs2();
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d spread = (sum_squares / n - mean.cwiseAbs2()).cwiseSqrt();
  const double prior_along = std::sqrt(prior.covariance(0, 0));
  EXPECT_GT(spread.x(), 0.6 * prior_along) << "along: the prior's spread, " << prior_along;
  EXPECT_LT(spread.x(), 1.5 * prior_along);
  EXPECT_LT(spread.y(), 0.3 * spread.x()) << "across: held by the walls";
  EXPECT_LT(std::abs(mean.y()), 0.01);
}

TEST(Proposal, RejectsNonsenseOptions) {
  const ScanMatcher matcher;
  ProposalOptions options;
  options.likelihood_gain = 0.0;
  EXPECT_THROW(Proposal(options, matcher), ConfigError);
  options = {};
  options.min_match_score = 2.0;
  EXPECT_THROW(Proposal(options, matcher), ConfigError);
}

}  // namespace
}  // namespace laserslam

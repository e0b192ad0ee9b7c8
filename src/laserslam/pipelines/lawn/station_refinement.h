#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/matching/scan_matcher.h"

namespace laserslam {

// One scan point (station) of the mower for the refinement: its level-scan hits in the map frame
// at its GPS pose, where it stands, and how well GPS knows that pose (1 sigma).
struct StationPoints {
  SensedPoints points;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double sigma_m = 0.1;
  double sigma_rad = 0.01;
};

// The matcher options for pairs of stations (ScanMatcher's point-map match): the level scans of
// a garden hold few points on few surfaces, seen from both sides, so points meet points of the
// same facing only (point-to-line, blobs point to point), around a prior from GPS, over a window
// of a metre and ±0.04 rad in 4 cm / 0.01 rad steps scored on about 150 points, and ICP may move
// at most 1.5 steps from the search's optimum (it slides along a hedge otherwise: docs/lawn.md).
ScanMatcherOptions station_matcher_options();

struct StationRefinementOptions {
  int iterations = 3;                 // match all pairs, solve, repeat
  double max_pair_distance_m = 12.0;  // stations farther apart are not matched
  // The matcher's information counts every point as independent; real errors are correlated
  // (one surface, one range bias), so it is scaled down before it meets the GPS priors.
  double information_scale = 0.1;
  // > 0: pair constraints are reweighted (Cauchy of their translation residual, this scale)
  // so that a wrong match is outvoted by the consistent ones; 0: plain least squares.
  double robust_pair_m = 0.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("iterations", iterations);
    v("max_pair_distance_m", max_pair_distance_m);
    v("information_scale", information_scale);
    v("robust_pair_m", robust_pair_m);
  }
  void validate() const;
};

struct StationRefinement {
  // Correction of each station, (x, y, theta) about its centre: p -> R(theta)(p - c) + c + t.
  std::vector<Pose2> corrections;
  std::vector<std::size_t> matched_pairs;  // accepted pair matches per station (last iteration)
  std::size_t pairs_tried = 0;
  std::size_t pairs_accepted = 0;
};

// Refines GPS station poses with the level scans: every pair of nearby stations is matched
// (ScanMatcher on point sets, scan j against scan i), each accepted match a relative-pose
// constraint weighted by its information; with a Gaussian prior per station from GPS, the
// corrections are the least-squares solution of this small pose graph (linearised for small
// corrections; a few iterations re-match at the corrected poses). Unlike matching each station
// against a merged map, every station is placed by all its overlaps at once, and a station the
// scene does not constrain keeps its GPS pose.
StationRefinement refine_stations(const std::vector<StationPoints>& stations,
                                  const ScanMatcher& matcher,
                                  const StationRefinementOptions& options);

}  // namespace laserslam

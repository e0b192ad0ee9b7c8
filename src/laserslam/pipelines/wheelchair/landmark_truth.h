#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/sim/world.h"

namespace laserslam {

// The landmarks a level laser at `laser_height_m` can find in a simulated world: footprint
// vertices turning by 30..150° (building corners, both convex and concave) of objects that
// reach the laser's height, and the centres of cylinders up to `max_pole_radius_m`.
std::vector<Landmark> landmark_truth(const World& world, double laser_height_m,
                                     double max_pole_radius_m = 0.4);

struct LandmarkMapErrors {
  std::size_t mapped = 0;      // estimated landmarks
  std::size_t matched = 0;     // within the match distance of a true landmark of the same kind
  std::size_t spurious = 0;    // mapped but matching nothing
  std::size_t duplicates = 0;  // matched to a true landmark another estimate already took
  double rmse_m = 0.0;         // over the matched (each truth's nearest estimate)
  double max_error_m = 0.0;
};

// Each estimate is paired with its nearest true landmark of the same kind.
LandmarkMapErrors evaluate_landmark_map(const std::vector<Landmark>& estimated,
                                        const std::vector<Landmark>& truth,
                                        double match_distance_m);

struct TrajectoryErrors {
  std::size_t poses = 0;
  double rmse_m = 0.0;
  double max_m = 0.0;
  double final_m = 0.0;
  double heading_rmse_deg = 0.0;
};

// Position and heading error of `estimate` against `truth` (interpolated at each estimate's
// time; poses outside the truth's time span are skipped). Both in one frame: no alignment.
TrajectoryErrors evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth);

}  // namespace laserslam

#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/matching/matchable_map.h"
#include "laserslam/slam/rbpf.h"
#include "laserslam/slam/scan_stream.h"

namespace laserslam {

// The back end after the particle filter: every scan is matched against the best particle's
// final map, and a pose graph of those scan-to-map constraints plus odometry between
// consecutive scans is solved; the map is then rebuilt at the refined poses (and the matching
// repeated against it, `passes` times). Odometry is precise over short distances and a scan
// matcher against a consistent map is precise in heading and over long ones; the graph takes
// each where it is strong. GMapping reports the filter's best particle as it is.
struct RefinementOptions {
  bool enabled = true;
  int passes = 2;
  // Scale on the matcher's information (neighbouring beams are not independent); with the
  // matcher's defaults about 2-3 cm of standard deviation per scan.
  double matching_information_scale = 0.1;
  double min_match_score = 0.3;  // weaker matches add no constraint
  // Odometry between consecutive scans: sigma² = floor² + (per_m · distance)² (+ per_rad ·
  // turn for rotation). Without odometry the filter's own motion takes its place.
  double translation_sigma_per_m = 0.05;
  double rotation_sigma_per_rad = 0.5;
  double rotation_sigma_per_m = 0.1;
  double translation_sigma_floor_m = 0.002;
  double rotation_sigma_floor_rad = 0.002;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("passes", passes);
    v("matching_information_scale", matching_information_scale);
    v("min_match_score", min_match_score);
    v("translation_sigma_per_m", translation_sigma_per_m);
    v("rotation_sigma_per_rad", rotation_sigma_per_rad);
    v("rotation_sigma_per_m", rotation_sigma_per_m);
    v("translation_sigma_floor_m", translation_sigma_floor_m);
    v("rotation_sigma_floor_rad", rotation_sigma_floor_rad);
  }
  void validate() const;
};

struct RefinementInput {
  Trajectory trajectory;               // the filter's, one pose per scan of this run
  Trajectory odometry;                 // one per scan, or empty without odometry
  std::vector<std::size_t> map_scans;  // the scans the map is built from (the filter's updates)
  std::string laser;
  bool with_odometry = true;
  const OccupancyGrid* prior_map = nullptr;  // resuming: the earlier run's map, kept under this one
};

struct RefinementResult {
  Trajectory trajectory;
  OccupancyGrid grid;
  std::size_t constraints = 0;      // scan-to-map constraints of the last pass
  double chi_squared_before = 0.0;  // of the last pass' graph at its start and end
  double chi_squared_after = 0.0;
  int passes = 0;
};

// The map of input.map_scans at their poses in input.trajectory, with its distance field (the
// log is read again). Throws InputError when the log yields other scans than the input's.
MatchableMap build_map_at(const SourceOpener& open, const RefinementInput& input,
                          const RbpfOptions& slam);

// Throws InputError when a pass over the log yields other scans than the filter saw.
RefinementResult refine_trajectory(const SourceOpener& open, const RefinementInput& input,
                                   const DistanceField& final_field, const RbpfOptions& slam,
                                   const RefinementOptions& options,
                                   const ProgressCallback& progress = {});

}  // namespace laserslam

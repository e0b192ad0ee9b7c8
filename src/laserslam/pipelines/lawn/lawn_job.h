#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/geometry/local_tangent_plane.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/perception/gps_imu_trajectory.h"
#include "laserslam/perception/laser_rig.h"
#include "laserslam/perception/lawn_objects.h"
#include "laserslam/perception/layered_grid.h"
#include "laserslam/perception/scan_projection.h"
#include "laserslam/pipelines/lawn/lawn_input.h"
#include "laserslam/pipelines/lawn/station_refinement.h"
#include "laserslam/slam/known_pose_mapper.h"

namespace laserslam {

// The mower stops at scan points ("stations"): a level scan, then the tilted ones.
struct StationOptions {
  // |tilt| at or below this is a level scan; a level scan after a tilted one starts a station.
  double level_tilt_rad = 0.01;
  // Scans farther apart than this in time belong to different stations (the mower drove).
  double max_scan_gap_s = 2.0;
  // The mower stands still during a station: its pose is the mean of the GPS fixes and IMU
  // orientations over the station (a static average). false: each scan gets the pose
  // interpolated at its own time.
  bool average_pose = true;
  // A pause in scanning longer than this starts a new pass over the field: a later pass
  // replaces what an earlier one saw (LayeredGrid).
  double new_pass_gap_s = 60.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("level_tilt_rad", level_tilt_rad);
    v("max_scan_gap_s", max_scan_gap_s);
    v("average_pose", average_pose);
    v("new_pass_gap_s", new_pass_gap_s);
  }
  void validate() const;
};

struct LawnJobOptions {
  LaserRigOptions rig;
  GpsImuPoseOptions poses;
  StationOptions stations;
  // false: level scans only (2D mapping, the thesis's first experiment); true: level and tilted
  // scans (2D mapping with 3D perception).
  bool use_tilted_scans = true;
  // Correct the stations' GPS poses by matching their level scans pairwise and solving the
  // small pose graph (station_refinement.h). With averaged station poses each station's prior
  // is the standard error of its mean pose (from the scatter of its fixes and headings), at
  // least refine_min_prior_sigma_m / _rad; otherwise matcher.prior_sigma_m / _rad.
  bool refine_with_level_scans = false;
  StationRefinementOptions refinement;
  double refine_min_prior_sigma_m = 0.005;
  double refine_min_prior_sigma_rad = 0.001;
  // The tilted scans' hits join the match (always when the map uses them; with
  // refine_with_tilted_scans also for a level-only map: the mower stood still for all scans of
  // a station) where a station saw one place (a cell of this size) at heights spanning at least
  // refine_vertical_extent_m: vertical faces and posts.
  bool refine_with_tilted_scans = false;
  double refine_vertical_cell_m = 0.05;
  double refine_vertical_extent_m = 0.05;
  ScanMatcherOptions matcher = station_matcher_options();
  ScanProjectionOptions projection;
  LayeredGridOptions layers;
  ObjectExtractionOptions objects;
  KnownPoseMapperOptions level_map;  // occupancy grid of the level scans (map.pgm)
  MapExportOptions map_export;

  LawnJobOptions();  // the simulated lawn mower's rig; LMS200: 8 m usable range
  template <typename Visitor>
  void visit(Visitor& v) {
    v("rig", rig);
    v("poses", poses);
    v("stations", stations);
    v("use_tilted_scans", use_tilted_scans);
    v("refine_with_level_scans", refine_with_level_scans);
    v("refinement", refinement);
    v("refine_min_prior_sigma_m", refine_min_prior_sigma_m);
    v("refine_min_prior_sigma_rad", refine_min_prior_sigma_rad);
    v("refine_with_tilted_scans", refine_with_tilted_scans);
    v("refine_vertical_cell_m", refine_vertical_cell_m);
    v("refine_vertical_extent_m", refine_vertical_extent_m);
    v("matcher", matcher);
    v("projection", projection);
    v("layers", layers);
    v("objects", objects);
    v("level_map", level_map);
    v("map_export", map_export);
  }
  void validate() const;
};

struct LawnStation {
  std::size_t first_scan = 0;  // scans [first_scan, end_scan) of the input
  std::size_t end_scan = 0;
  int pass = 0;
  Eigen::Isometry3d map_from_body = Eigen::Isometry3d::Identity();
  // Standard errors of the averaged pose (0: not averaged).
  double position_sigma_m = 0.0;
  double yaw_sigma_rad = 0.0;
  bool refined = false;  // the level-scan match was accepted
  // What the refinement changed: map-frame shift of the body origin and turn.
  Pose2 correction;
};

struct LawnJobResult {
  LayeredGrid layers;
  KnownPoseMapper level_map;
  std::vector<LawnObject> objects;
  std::vector<LawnStation> stations;
  Trajectory trajectory;  // body poses of the stations on the plane
  GeodeticPoint origin;   // of the map frame (east-north-up)
  Metrics metrics;
};

// source (LawnInput) → GPS+IMU poses per station (optionally refined by matching level scans)
// → tilted-scan projection and height classes → layered grid → objects. Throws InputError
// naming the scan for a scan without a gimbal angle, with a tilt out of the rig's range, or
// without a pose (GPS/IMU gap, before/after the streams).
LawnJobResult run_lawn_job(const LawnInput& input, const LawnJobOptions& options,
                           const ProgressCallback& progress = {});

// map.pgm/.yaml/.png (level occupancy grid), layers.png (layered map with objects drawn),
// objects.json, stations.tum and metrics.json.
void write_lawn_outputs(const std::filesystem::path& directory, const LawnJobResult& result,
                        const LawnJobOptions& options);

}  // namespace laserslam

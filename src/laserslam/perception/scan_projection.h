#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// What a laser point hit, from its height above the ground ("2D mapping with 3D perception").
enum class HeightClass : std::uint8_t { kGround, kLowObject, kObstacle };
const char* height_class_name(HeightClass height_class);

struct HeightClassOptions {
  // Points lower than this above the ground are ground (grass, bumps, range noise).
  double ground_margin_m = 0.05;
  // Points within this of the laser's height, or above, belong to tall obstacles: things a level
  // scan sees. Between the two margins a point is on a low object, which only a tilted scan sees.
  double obstacle_margin_m = 0.10;
  // A ray is evidence against a tall obstacle only where it runs within this of the laser's
  // height: lower down a tilted ray may pass under a table top that the level scan hits.
  double crossing_margin_m = 0.01;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("ground_margin_m", ground_margin_m);
    v("obstacle_margin_m", obstacle_margin_m);
    v("crossing_margin_m", crossing_margin_m);
  }
  void validate() const;
};

// height_m and laser_height_m are above the ground under the platform.
HeightClass classify_height(double height_m, double laser_height_m,
                            const HeightClassOptions& options);

struct ProjectedPoint {
  Eigen::Vector3d point_m;  // map frame; its (x, y) is the projection on the horizontal plane
  double height_m = 0.0;    // above the ground
  HeightClass height_class = HeightClass::kGround;
};

// One scan taken to the map frame in 3D and projected on the virtual horizontal plane.
struct ProjectedGimbalScan {
  double timestamp_s = 0.0;
  double tilt_rad = 0.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  // laser origin, map frame
  double laser_height_m = 0.0;                         // above the ground
  double ground_z_m = 0.0;                             // map z of the ground plane
  // Height above the ground from which a ray tells about tall obstacles (laser height less the
  // crossing margin): where it runs lower it may pass under a table top.
  double crossing_height_m = 0.0;
  std::vector<ProjectedPoint> points;  // the hits
  // No-return beams: where each would have met the ground, or its end at the clear distance
  // when it never does. Evidence of free space up to there, never a hit.
  std::vector<Eigen::Vector3d> free_ends_m;
};

struct ScanProjectionOptions {
  HeightClassOptions height;
  // No-return beams clear space up to this distance (0: they are ignored).
  double no_return_clear_distance_m = 5.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("height", height);
    v("no_return_clear_distance_m", no_return_clear_distance_m);
  }
  void validate() const;
};

// Beam i of `scan` is the laser-frame point (r cos a, r sin a, 0); `map_from_laser` (see
// laser_rig.h) takes it to the map, where its height above the ground plane z = ground_z_m
// decides its class.
ProjectedGimbalScan project_scan(const LaserScan& scan, double tilt_rad,
                                 const Eigen::Isometry3d& map_from_laser, double ground_z_m,
                                 const ScanProjectionOptions& options);

}  // namespace laserslam

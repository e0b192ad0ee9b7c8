#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/geometry/local_tangent_plane.h"
#include "laserslam/io/metrics.h"
#include "laserslam/perception/lawn_objects.h"

namespace laserslam {

// An object whose true place and size are known (the simulator's table and flower bed).
struct LawnTruthObject {
  std::string name;  // metrics key part: "table", "flower_bed"
  LawnLayer layer = LawnLayer::kObstacle;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  // world frame: east-north-up at the datum
  double length_m = 0.0;
  double width_m = 0.0;
  double yaw_deg = 0.0;
};

// What a folder written by `laserslam sim --scenario lawn` says beyond the logs: the GPS datum
// the world frame is anchored at (sensors.gps.origin_lat_lon_alt) and the objects' truth
// (dimensions.table, dimensions.flower_bed).
struct LawnScenarioInfo {
  std::filesystem::path file;
  std::optional<GeodeticPoint> datum;
  std::vector<LawnTruthObject> objects;
};

// scenario.yaml of `directory` when there is one; nothing otherwise. Throws InputError naming
// the file and key for a malformed datum or object entry.
std::optional<LawnScenarioInfo> read_lawn_scenario(const std::filesystem::path& directory);

// The object of `layer` whose fitted rectangle's centre lies nearest `center_m`, if one lies
// closer than `radius_m`; nullptr otherwise.
const LawnObject* nearest_object(const std::vector<LawnObject>& objects, LawnLayer layer,
                                 const Eigen::Vector2d& center_m, double radius_m);

// The object of the truth's layer nearest its centre (within match_radius_m) against the truth,
// as truth_<name>_found, _length_m, _width_m, _length_error_mm, _width_error_mm (signed) and
// _center_error_mm. The objects must be in the truth's frame (the map frame anchored at the
// scenario's datum).
void add_truth_metrics(Metrics& metrics, const std::vector<LawnObject>& objects,
                       const std::vector<LawnTruthObject>& truth, double match_radius_m = 0.6);

// How far the station positions are from the true ones once their common offset is taken out:
// a shift of every station moves the whole map but changes no object's size, so what the
// dimensions feel is the spread about that offset.
struct StationPoseError {
  Eigen::Vector2d common_offset_m = Eigen::Vector2d::Zero();  // mean of estimate - truth
  double rms_m = 0.0;    // of the errors about the common offset
  double worst_m = 0.0;  // largest of them
};

// `estimated` and `truth` are the stations' positions on the plane, in the same order and frame.
StationPoseError station_pose_error(const std::vector<Eigen::Vector2d>& estimated,
                                    const std::vector<Eigen::Vector2d>& truth);

}  // namespace laserslam

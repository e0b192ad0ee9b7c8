#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "laserslam/matching/oriented_points.h"
#include "laserslam/matching/point_index.h"
#include "laserslam/matching/pose_refinement.h"

namespace laserslam {

// How scan points meet a map of points (ScanMatcher's point-map match).
struct PointToLineOptions {
  // Correspondences: the nearest map point within gate_m whose oriented normal is within
  // acos(min_normal_cosine) of the scan point's (points on lines only with points on lines
  // facing the same way).
  double gate_m = 0.10;
  double min_normal_cosine = 0.8;
  // Neighbourhood of the surface normals (orient_points).
  double normal_radius_m = 0.10;
  double max_normal_radius_m = 0.40;
  // Blobs (posts, trunks, corners) are matched point to point when this is set, each moved on
  // along its beam by blob_radius_m first: a post seen from different sides then meets at its
  // centre instead of centimetres apart.
  bool match_blobs = true;
  double blob_radius_m = 0.05;
  // A match also needs this share of the scan's points within the gate.
  double min_matched_fraction = 0.2;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("gate_m", gate_m);
    v("min_normal_cosine", min_normal_cosine);
    v("normal_radius_m", normal_radius_m);
    v("max_normal_radius_m", max_normal_radius_m);
    v("match_blobs", match_blobs);
    v("blob_radius_m", blob_radius_m);
    v("min_matched_fraction", min_matched_fraction);
  }
  void validate() const;
};

// A map of oriented points ready for correspondence queries.
struct PointMap {
  OrientedPoints points;
  PointIndex index;

  PointMap(OrientedPoints oriented, double gate_m)
      : points(std::move(oriented)), index(points.points, gate_m) {}
};

// Point-to-line residuals (Censi 2008, PL-ICP) of scan points against their correspondences at a
// pose, point to point for blobs, each of weight 1/σ² (σ: the points' noise); a Gauss-Newton
// system with data association redone at the pose. The score is the share of points matched.
PoseLinearization linearize_point_to_line(const PointMap& map, const OrientedPoints& scan,
                                          const Eigen::Vector3d& pose, double sigma_m,
                                          const PointToLineOptions& options);

}  // namespace laserslam

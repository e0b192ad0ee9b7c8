#pragma once

#include <Eigen/Core>
#include <vector>

namespace laserslam {

// Points on the plane with the position of the sensor that saw each: the matcher orients every
// point's surface normal towards its sensor, so that the two faces of a thin object (a table
// top seen from the north and from the south) are never taken for one another.
struct SensedPoints {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> sensors;  // one per point
};

// Points with the unit normal of their surface, turned towards the sensor; a zero normal marks
// a blob (a post, a trunk, a corner: no line-like neighbourhood).
struct OrientedPoints {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;

  static bool is_blob(const Eigen::Vector2d& normal) { return normal.squaredNorm() < 0.5; }
};

// Normals by PCA of each point's neighbourhood: the points within normal_radius_m, or the eight
// nearest within max_normal_radius_m where they are sparser (a far wall's points lie farther
// apart than a near one's). Blobs stand for their centre: each moved on along its beam by
// blob_radius_m, so that views of a post from different sides meet.
OrientedPoints orient_points(const SensedPoints& set, double normal_radius_m,
                             double max_normal_radius_m, double blob_radius_m);

}  // namespace laserslam

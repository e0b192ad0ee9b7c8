#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

struct ContourOptions {
  // Consecutive hits further apart than max(jump_distance_m, jump_ratio · range) start a new
  // contour: a range jump is an occlusion edge, not a bend of one surface.
  double jump_distance_m = 0.25;
  double jump_ratio = 0.06;
  // Beams beyond this range are treated as no-returns (far points are sparse and noisy).
  double max_range_m = 18.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("jump_distance_m", jump_distance_m);
    v("jump_ratio", jump_ratio);
    v("max_range_m", max_range_m);
  }
  void validate() const;
};

// A run of consecutive hits on one surface, in the laser frame.
struct Contour {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::size_t> beams;  // beam index of each point
  // Whether the neighbour beyond each end is further away (or no return): then that end is an
  // occluding edge of this contour, i.e. the contour stands in front of what is next to it.
  bool front_at_start = true;
  bool front_at_end = true;

  std::size_t size() const { return points.size(); }
};

// Splits a scan into contours at range jumps and no-return beams. Every hit lands in exactly
// one contour, in beam order.
std::vector<Contour> split_contours(const LaserScan& scan, const ContourOptions& options);

}  // namespace laserslam

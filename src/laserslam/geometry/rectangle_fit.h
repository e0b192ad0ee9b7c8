#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/oriented_rectangle.h"

namespace laserslam {

struct RectangleFitOptions {
  // Points farther than this from every side of the starting rectangle are left out.
  double initial_gate_m = 0.10;
  // Later rounds keep points within max(min_gate_m, gate_sigmas · rms residual) of a side.
  double min_gate_m = 0.015;
  double gate_sigmas = 3.0;
  int iterations = 6;
  // A side needs this many points to be fitted; otherwise it is placed at the outermost point.
  std::size_t min_side_points = 3;
  // The starting rectangle's sides are moved past stray points: each starts at the window of
  // ±initial_gate_m holding the most points within start_band_fraction of the rectangle's
  // extent from its outermost point (a misregistered scan's few points beyond a face must not
  // place that face).
  bool robust_start = true;
  double start_band_fraction = 0.25;
};

// Which sides of the fitted rectangle carried points. Sides: 0 at +length/2, 1 at +width/2,
// 2 at -length/2, 3 at -width/2 (counter-clockwise from the length axis).
struct RectangleFit {
  OrientedRectangle rectangle;
  std::array<std::size_t, 4> side_points{};
  double rms_residual_m = 0.0;
  bool length_fitted = false;  // both sides across the length carried points
  bool width_fitted = false;
};

// Least-squares rectangle through points on an object's outline (e.g. laser hits on the
// vertical faces of a box, projected on the ground). Each point is given to the nearest side of
// the current rectangle; the four side lines share one orientation and are fitted together in
// total least squares: with per-side scatter matrices S₀..S₃ about their means, the normal n of
// sides 0/2 minimises nᵀ(S₀+S₂)n + n⊥ᵀ(S₁+S₃)n⊥ = nᵀ(S₀+S₂−S₁−S₃)n + const, the eigenvector
// of the smallest eigenvalue; each side's offset is then its points' mean projection. Unlike
// extents of cells or points, the result is not quantised by a grid and its noise falls as
// 1/√(points per side). `initial` is usually the minimum-area rectangle of the points' hull.
RectangleFit fit_rectangle(const std::vector<Eigen::Vector2d>& points,
                           const OrientedRectangle& initial,
                           const RectangleFitOptions& options = {});

}  // namespace laserslam

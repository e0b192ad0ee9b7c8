#pragma once

#include <optional>

#include "laserslam/landmarks/contour.h"
#include "laserslam/landmarks/curvature_scale_space.h"
#include "laserslam/landmarks/landmark.h"

namespace laserslam {

struct CornerRefinementOptions {
  // Fit a line to the raw points on each side of the CSS corner and place the landmark where
  // they cross: sub-beam accuracy, and a covariance from the fits. Off: the landmark is the
  // contour point CSS found at its finest scale.
  bool intersect_sides = true;
  double side_length_m = 0.6;  // contour used on each side of the corner
  int min_side_points = 3;
  // The split between the sides is searched this many points either side of the CSS corner
  // (the finest-scale extremum can sit one beam off the true corner under noise).
  int max_shift_points = 2;
  double max_line_rms_m = 0.03;         // a rounded bend or clutter fits worse: not a corner
  double max_offset_m = 0.2;            // the crossing must stay this close to the CSS point
  double range_noise_m = 0.01;          // floor of the point noise used for the covariance
  double min_position_sigma_m = 0.005;  // floor of each axis of the covariance

  template <typename Visitor>
  void visit(Visitor& v) {
    v("intersect_sides", intersect_sides);
    v("side_length_m", side_length_m);
    v("min_side_points", min_side_points);
    v("max_shift_points", max_shift_points);
    v("max_line_rms_m", max_line_rms_m);
    v("max_offset_m", max_offset_m);
    v("range_noise_m", range_noise_m);
    v("min_position_sigma_m", min_position_sigma_m);
  }
  void validate() const;
};

// The corner landmark of a CSS corner, or nullopt when its sides are not two straight lines
// meeting at more than `min_corner_angle_rad`.
std::optional<Landmark> refine_corner(const Contour& contour, const CssCorner& corner,
                                      double min_corner_angle_rad,
                                      const CornerRefinementOptions& options);

}  // namespace laserslam

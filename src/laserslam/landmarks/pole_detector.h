#pragma once

#include <optional>

#include "laserslam/landmarks/contour.h"
#include "laserslam/landmarks/landmark.h"

namespace laserslam {

// Poles and tree trunks: small contours standing in front of what is next to them, fitted with
// a circle whose centre is the landmark.
struct PoleDetectorOptions {
  double min_radius_m = 0.02;
  double max_radius_m = 0.4;
  // Two beams suffice for an isolated small pole (the width prior fixes its radius): a 12 cm
  // pole covers two 0.5° beams out to 13 m but three only to 7 m, and on a sidewalk such poles
  // are often the only landmarks in view.
  int min_points = 2;
  double max_fit_rms_m = 0.025;
  double range_noise_m = 0.01;
  double min_position_sigma_m = 0.005;
  // Both ends must be occluding edges (the neighbours are further away or no return).
  bool require_isolated = true;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("min_radius_m", min_radius_m);
    v("max_radius_m", max_radius_m);
    v("min_points", min_points);
    v("max_fit_rms_m", max_fit_rms_m);
    v("range_noise_m", range_noise_m);
    v("min_position_sigma_m", min_position_sigma_m);
    v("require_isolated", require_isolated);
  }
  void validate() const;
};

// The pole landmark of a contour (centre, covariance, radius in `shape`), or nullopt.
//
// A circle through 3-6 points with 1 cm noise on a 5-10 cm pole is ill-conditioned: noise can
// flip the arc so the best circle lies in front of the points. The fit therefore carries a prior
// on the radius from the angular width the pole covers (n beams see an angle of about n beam
// spacings: r = d·sin(w/2) / (1 − sin(w/2)) with d the nearest range), good to half a beam.
std::optional<Landmark> detect_pole(const Contour& contour, const PoleDetectorOptions& options);

}  // namespace laserslam

#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace laserslam {

// A planar polyline parameterised by path length s, smoothed with a Gaussian of scale σ (m).
//
// The polyline is the linear interpolant of the contour points, extended beyond both ends along
// its first and last segment (so that the ends add no curvature). For a piecewise linear x(s) the
// convolutions with the Gaussian's derivatives are exact and need no resampling:
//   X'(s)  = (x * g')(s)  = t_0 + Σ_j Δt_j Φ((s − s_j)/σ)
//   X''(s) = (x * g'')(s) = Σ_j Δt_j g_σ(s − s_j)
// where t_k is the unit direction of segment k, Δt_j = t_j − t_{j−1} the change of direction at
// vertex j (path length s_j), Φ the standard normal CDF and g_σ the Gaussian of scale σ.
class SmoothedCurve {
 public:
  // Points closer than 1e-9 m to their predecessor are dropped.
  explicit SmoothedCurve(const std::vector<Eigen::Vector2d>& points);

  std::size_t size() const { return arc_length_m_.size(); }  // vertices kept
  double length_m() const { return arc_length_m_.empty() ? 0.0 : arc_length_m_.back(); }
  double arc_length_m(std::size_t vertex) const { return arc_length_m_[vertex]; }
  // Index into the constructor's points of each kept vertex.
  std::size_t source_index(std::size_t vertex) const { return source_index_[vertex]; }

  // Smoothed first and second derivatives at path length s.
  Eigen::Vector2d first_derivative(double s_m, double sigma_m) const;
  Eigen::Vector2d second_derivative(double s_m, double sigma_m) const;
  // Curvature of the smoothed curve, κ = (X'·Y'' − X''·Y') / |X'|³ (1/m, + turns left). The
  // division by the speed³ makes it the true curvature: after smoothing s is no longer the path
  // length of the smoothed curve (the curve shortens across a bend, |X'| < 1 there), and the
  // un-normalised form would mix the bend with that shortening.
  double curvature(double s_m, double sigma_m) const;
  // Change of the smoothed tangent direction between s − w and s + w (rad, + turns left).
  double turning_angle(double s_m, double half_width_m, double sigma_m) const;

 private:
  std::vector<double> arc_length_m_;
  std::vector<std::size_t> source_index_;
  std::vector<Eigen::Vector2d> tangent_;  // tangent_[k]: segment k (vertex k → k+1)
};

struct CurvatureScaleSpaceOptions {
  // Scales as fractions of the contour's path length (Mokhtarian & Mackworth normalise the path
  // length to [0, 1]); the wheelchair paper used σ = 5e-4 ... 1.05e-2 in steps of 5e-4.
  double sigma_min_normalized = 5e-4;
  double sigma_max_normalized = 1.05e-2;
  double sigma_step_normalized = 5e-4;
  // Floor of the coarse (selection) scale. On a short laser contour (2 m, 40 points) the
  // normalised σ_max is 2 cm, below the beam spacing, where curvature is range noise; selection
  // needs a few beams of smoothing.
  double min_selection_sigma_m = 0.12;
  // A corner is selected when the curve turns by at least this much across ±2σ at the selection
  // scale (straight walls turn by noise only; rounded bends are rejected later by line fits).
  double min_corner_angle_deg = 35.0;
  // Contours with fewer points hold no corner; a corner needs this much contour on either side.
  int min_points = 7;
  int min_side_points = 3;
  double min_side_length_m = 0.12;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("sigma_min_normalized", sigma_min_normalized);
    v("sigma_max_normalized", sigma_max_normalized);
    v("sigma_step_normalized", sigma_step_normalized);
    v("min_selection_sigma_m", min_selection_sigma_m);
    v("min_corner_angle_deg", min_corner_angle_deg);
    v("min_points", min_points);
    v("min_side_points", min_side_points);
    v("min_side_length_m", min_side_length_m);
  }
  void validate() const;
};

// A curvature extremum selected at the coarse scale and tracked down to the finest one.
struct CssCorner {
  std::size_t index = 0;           // contour point (constructor index) at the finest scale
  std::size_t coarse_index = 0;    // contour point where it was selected
  double arc_length_m = 0.0;       // path length of `index`
  double turning_angle_rad = 0.0;  // at the selection scale, signed
  double selection_sigma_m = 0.0;
  double curvature_per_m = 0.0;  // at the selection scale
};

// Corners of one contour by curvature scale space: extrema of |κ| at the coarse scale select
// candidates, each is followed through the finer scales to the extremum nearest to it, and the
// finest scale places it. Returned in path-length order.
std::vector<CssCorner> find_css_corners(const std::vector<Eigen::Vector2d>& points,
                                        const CurvatureScaleSpaceOptions& options);

}  // namespace laserslam

#include "laserslam/geometry/rectangle_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace laserslam {
namespace {

// Side s of a rectangle: its outward normal and the offset of the line along it.
struct SideLine {
  Eigen::Vector2d normal;
  double offset;
};

std::array<SideLine, 4> side_lines(const Eigen::Vector2d& center, const Eigen::Vector2d& u,
                                   double half_a, double half_b) {
  const Eigen::Vector2d v(-u.y(), u.x());
  return {SideLine{u, u.dot(center) + half_a}, SideLine{v, v.dot(center) + half_b},
          SideLine{-u, -u.dot(center) + half_a}, SideLine{-v, -v.dot(center) + half_b}};
}

// Where a face lies along `axis` (the side at the largest projections, or the smallest when
// `sign` < 0): among the projections within `band` of the extreme, the centre of the window of
// ±`window` that holds the most of them (outermost on ties). A few stray points beyond the face
// (a misregistered scan's) then do not place it; the face's own points outnumber them.
double densest_face(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& axis,
                    double sign, double band, double window) {
  std::vector<double> values;
  values.reserve(points.size());
  for (const auto& p : points) values.push_back(sign * axis.dot(p));
  std::sort(values.begin(), values.end(), std::greater<>());
  const double inner = values.front() - band;
  std::size_t best_count = 0;
  double best_sum = values.front();
  std::size_t low = 0;   // first value within window above the candidate
  std::size_t high = 0;  // one past the last value within window below it
  double sum = 0.0;      // of values[low, high)
  for (std::size_t i = 0; i < values.size() && values[i] >= inner; ++i) {
    while (high < values.size() && values[high] >= values[i] - window) sum += values[high++];
    while (values[low] > values[i] + window) sum -= values[low++];
    if (high - low > best_count) {
      best_count = high - low;
      best_sum = sum;
    }
  }
  return sign * best_sum / static_cast<double>(std::max<std::size_t>(best_count, 1));
}

// The rectangle during the iterations: the length axis, the centre and the half sizes.
struct Estimate {
  Eigen::Vector2d u;
  Eigen::Vector2d center;
  double half_a;
  double half_b;
};

// Each side starts at its face's densest window, not at the outermost point: a side placed at a
// stray point would gate away its own face's points (they lie farther from it than the gate).
Estimate robust_start(const std::vector<Eigen::Vector2d>& points, const OrientedRectangle& initial,
                      const RectangleFitOptions& options, Estimate start) {
  const Eigen::Vector2d& u = start.u;
  const Eigen::Vector2d v(-u.y(), u.x());
  const double gate = options.initial_gate_m;
  const double band_a = options.start_band_fraction * initial.length_m;
  const double band_b = options.start_band_fraction * initial.width_m;
  const double a_high = densest_face(points, u, 1.0, band_a, gate);
  const double a_low = densest_face(points, u, -1.0, band_a, gate);
  const double b_high = densest_face(points, v, 1.0, band_b, gate);
  const double b_low = densest_face(points, v, -1.0, band_b, gate);
  if (a_high > a_low && b_high > b_low) {
    start.center = 0.5 * (a_high + a_low) * u + 0.5 * (b_high + b_low) * v;
    start.half_a = 0.5 * (a_high - a_low);
    start.half_b = 0.5 * (b_high - b_low);
  }
  return start;
}

// Every point given to the nearest side within the gate (-1: none), and each side's mean.
struct SideAssignment {
  std::vector<int> side_of;
  std::array<std::size_t, 4> counts{};
  std::array<Eigen::Vector2d, 4> means;
};

SideAssignment assign_sides(const std::vector<Eigen::Vector2d>& points, const Estimate& e,
                            double gate) {
  const auto lines = side_lines(e.center, e.u, e.half_a, e.half_b);
  SideAssignment a;
  a.side_of.assign(points.size(), -1);
  std::array<Eigen::Vector2d, 4> sums;
  sums.fill(Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = gate;
    for (int s = 0; s < 4; ++s) {
      const double distance = std::abs(lines[s].normal.dot(points[i]) - lines[s].offset);
      if (distance <= best) {
        best = distance;
        a.side_of[i] = s;
      }
    }
    if (a.side_of[i] >= 0) {
      ++a.counts[a.side_of[i]];
      sums[a.side_of[i]] += points[i];
    }
  }
  for (int s = 0; s < 4; ++s) {
    a.means[s] = a.counts[s] > 0 ? Eigen::Vector2d(sums[s] / static_cast<double>(a.counts[s]))
                                 : Eigen::Vector2d::Zero();
  }
  return a;
}

// The length axis from the shared-normal total least squares (see the header); `u` unchanged
// when too few points were assigned.
Eigen::Vector2d shared_orientation(const std::vector<Eigen::Vector2d>& points,
                                   const SideAssignment& a, const Eigen::Vector2d& u,
                                   std::size_t min_side_points) {
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int s = a.side_of[i];
    if (s < 0) continue;
    const Eigen::Vector2d d = points[i] - a.means[s];
    scatter += (s % 2 == 0 ? 1.0 : -1.0) * d * d.transpose();
  }
  const auto& c = a.counts;
  if (c[0] + c[2] + c[1] + c[3] < 2 * min_side_points) return u;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  Eigen::Vector2d normal = solver.eigenvectors().col(0);
  if (normal.dot(u) < 0.0) normal = -normal;
  return normal.normalized();
}

// Offsets of the four sides along u (sides 0, 2) and v (sides 1, 3); a side without enough
// points goes to the outermost point on its side of the centre.
Estimate place_sides(const std::vector<Eigen::Vector2d>& points, const SideAssignment& a,
                     const Eigen::Vector2d& u, std::size_t min_side_points) {
  const Eigen::Vector2d v(-u.y(), u.x());
  std::array<double, 4> offset{};
  const std::array<Eigen::Vector2d, 4> axis = {u, v, u, v};
  for (int s = 0; s < 4; ++s) {
    if (a.counts[s] >= min_side_points) {
      offset[s] = axis[s].dot(a.means[s]);
      continue;
    }
    double extreme =
        s < 2 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    for (const auto& point : points) {
      const double value = axis[s].dot(point);
      extreme = s < 2 ? std::max(extreme, value) : std::min(extreme, value);
    }
    offset[s] = extreme;
  }
  return {u, 0.5 * (offset[0] + offset[2]) * u + 0.5 * (offset[1] + offset[3]) * v,
          0.5 * std::max(0.0, offset[0] - offset[2]), 0.5 * std::max(0.0, offset[1] - offset[3])};
}

// Rms residual of the points of the fitted sides, for the next gate and the fit quality.
double rms_residual(const std::vector<Eigen::Vector2d>& points, const SideAssignment& a,
                    const Estimate& e, std::size_t min_side_points) {
  const auto fitted = side_lines(e.center, e.u, e.half_a, e.half_b);
  double squares = 0.0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int s = a.side_of[i];
    if (s < 0 || a.counts[s] < min_side_points) continue;
    const double r = fitted[s].normal.dot(points[i]) - fitted[s].offset;
    squares += r * r;
    ++used;
  }
  return used > 0 ? std::sqrt(squares / static_cast<double>(used)) : 0.0;
}

// make_oriented_rectangle may swap the axes (length >= width) and turn the rectangle by a half
// turn: each fitted side's count goes to the output side with the same outward normal.
std::array<std::size_t, 4> counts_of_output_sides(const std::array<std::size_t, 4>& counts,
                                                  const Eigen::Vector2d& u,
                                                  const OrientedRectangle& output_rectangle) {
  const Eigen::Vector2d v(-u.y(), u.x());
  const std::array<Eigen::Vector2d, 4> normals = {u, v, -u, -v};
  const std::array<Eigen::Vector2d, 4> output = {
      output_rectangle.length_axis(), output_rectangle.width_axis(),
      -output_rectangle.length_axis(), -output_rectangle.width_axis()};
  std::array<std::size_t, 4> out = counts;
  for (int s = 0; s < 4; ++s) {
    int best = 0;
    for (int k = 1; k < 4; ++k) {
      if (normals[s].dot(output[k]) > normals[s].dot(output[best])) best = k;
    }
    out[best] = counts[s];
  }
  return out;
}

}  // namespace

RectangleFit fit_rectangle(const std::vector<Eigen::Vector2d>& points,
                           const OrientedRectangle& initial, const RectangleFitOptions& options) {
  RectangleFit fit;
  fit.rectangle = initial;
  if (points.empty()) return fit;
  Estimate e{initial.length_axis(), initial.center_m, 0.5 * initial.length_m,
             0.5 * initial.width_m};
  if (options.robust_start) e = robust_start(points, initial, options, e);
  double gate = options.initial_gate_m;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const SideAssignment sides = assign_sides(points, e, gate);
    const Eigen::Vector2d u = shared_orientation(points, sides, e.u, options.min_side_points);
    e = place_sides(points, sides, u, options.min_side_points);
    fit.rms_residual_m = rms_residual(points, sides, e, options.min_side_points);
    fit.side_points = sides.counts;
    gate = std::max(options.min_gate_m, options.gate_sigmas * fit.rms_residual_m);
  }
  fit.rectangle = make_oriented_rectangle(e.center, 2.0 * e.half_a, 2.0 * e.half_b,
                                          std::atan2(e.u.y(), e.u.x()));
  fit.side_points = counts_of_output_sides(fit.side_points, e.u, fit.rectangle);
  const auto& c = fit.side_points;
  fit.length_fitted = c[0] >= options.min_side_points && c[2] >= options.min_side_points;
  fit.width_fitted = c[1] >= options.min_side_points && c[3] >= options.min_side_points;
  return fit;
}

}  // namespace laserslam

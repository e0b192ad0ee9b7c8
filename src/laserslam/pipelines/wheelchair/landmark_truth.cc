#include "laserslam/pipelines/wheelchair/landmark_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "laserslam/geometry/angle.h"

namespace laserslam {

namespace {

Landmark landmark_of(LandmarkKind kind, const Eigen::Vector2d& position_m, double shape) {
  Landmark landmark;
  landmark.kind = kind;
  landmark.position_m = position_m;
  landmark.shape = shape;
  return landmark;
}

// Whether `p` lies inside one of the prisms other than `a` and `b`.
bool buried(const std::vector<const Prism*>& seen, const Eigen::Vector2d& p, const Prism* a,
            const Prism* b) {
  for (const Prism* other : seen) {
    if (other != a && other != b && point_in_polygon(other->footprint, p)) return true;
  }
  return false;
}

// The footprints' vertices turning by 30..150°; a vertex buried in another object is no corner
// of the outline the laser sees.
std::vector<Landmark> vertex_corners(const std::vector<const Prism*>& seen) {
  std::vector<Landmark> landmarks;
  for (const Prism* prism : seen) {
    const auto& f = prism->footprint;
    const std::size_t n = f.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d in = f[i] - f[(i + n - 1) % n];
      const Eigen::Vector2d out = f[(i + 1) % n] - f[i];
      const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
      if (turn < deg_to_rad(30.0) || turn > deg_to_rad(150.0)) continue;
      if (buried(seen, f[i], prism, prism)) continue;
      landmarks.push_back(landmark_of(LandmarkKind::kCorner, f[i], turn));
    }
  }
  return landmarks;
}

// Where segment p + t·r (0 < t < 1) properly crosses segment q + u·s (0 < u < 1).
std::optional<Eigen::Vector2d> crossing_of(const Eigen::Vector2d& p, const Eigen::Vector2d& r,
                                           const Eigen::Vector2d& q, const Eigen::Vector2d& s) {
  const double denominator = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denominator) < 1e-12) return std::nullopt;
  const Eigen::Vector2d qp = q - p;
  const double t = (qp.x() * s.y() - qp.y() * s.x()) / denominator;
  const double u = (qp.x() * r.y() - qp.y() * r.x()) / denominator;
  if (t <= 1e-9 || t >= 1.0 - 1e-9 || u <= 1e-9 || u >= 1.0 - 1e-9) return std::nullopt;
  return Eigen::Vector2d(p + t * r);
}

// Where the outlines of two touching objects cross (two walls joined into a U), the union has a
// corner that is a vertex of neither.
std::vector<Landmark> crossing_corners(const std::vector<const Prism*>& seen, const Prism* a,
                                       const Prism* b) {
  std::vector<Landmark> landmarks;
  const auto& fa = a->footprint;
  const auto& fb = b->footprint;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const Eigen::Vector2d p = fa[i];
    const Eigen::Vector2d r = fa[(i + 1) % fa.size()] - p;
    for (std::size_t j = 0; j < fb.size(); ++j) {
      const Eigen::Vector2d q = fb[j];
      const Eigen::Vector2d s = fb[(j + 1) % fb.size()] - q;
      const auto crossing = crossing_of(p, r, q, s);
      if (!crossing) continue;
      const double angle =
          std::acos(std::clamp(std::abs(r.normalized().dot(s.normalized())), 0.0, 1.0));
      if (!buried(seen, *crossing, a, b) && angle >= deg_to_rad(30.0)) {
        landmarks.push_back(
            landmark_of(LandmarkKind::kCorner, *crossing, std::numbers::pi - angle));
      }
    }
  }
  return landmarks;
}

}  // namespace

std::vector<Landmark> landmark_truth(const World& world, double laser_height_m,
                                     double max_pole_radius_m) {
  std::vector<const Prism*> seen;
  for (const Prism& prism : world.prisms) {
    if (prism.base_m <= laser_height_m && prism.top_m >= laser_height_m) seen.push_back(&prism);
  }
  std::vector<Landmark> landmarks = vertex_corners(seen);
  for (std::size_t a = 0; a < seen.size(); ++a) {
    for (std::size_t b = a + 1; b < seen.size(); ++b) {
      const std::vector<Landmark> crossings = crossing_corners(seen, seen[a], seen[b]);
      landmarks.insert(landmarks.end(), crossings.begin(), crossings.end());
    }
  }
  for (const Cylinder& cylinder : world.cylinders) {
    if (!(cylinder.base_m <= laser_height_m && cylinder.top_m >= laser_height_m)) continue;
    if (cylinder.radius_m > max_pole_radius_m) continue;
    landmarks.push_back(landmark_of(LandmarkKind::kPole, cylinder.center, cylinder.radius_m));
  }
  return landmarks;
}

LandmarkMapErrors evaluate_landmark_map(const std::vector<Landmark>& estimated,
                                        const std::vector<Landmark>& truth,
                                        double match_distance_m) {
  LandmarkMapErrors errors;
  errors.mapped = estimated.size();
  // Per true landmark, the nearest estimate's error; further estimates are duplicates.
  std::vector<double> best(truth.size(), std::numeric_limits<double>::infinity());
  for (const Landmark& e : estimated) {
    std::size_t nearest = truth.size();
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if (truth[t].kind != e.kind) continue;
      const double d = (truth[t].position_m - e.position_m).norm();
      if (d < distance) {
        distance = d;
        nearest = t;
      }
    }
    if (nearest == truth.size() || distance > match_distance_m) {
      ++errors.spurious;
      continue;
    }
    if (std::isfinite(best[nearest])) ++errors.duplicates;
    best[nearest] = std::min(best[nearest], distance);
  }
  double sum = 0.0;
  for (const double d : best) {
    if (!std::isfinite(d)) continue;
    ++errors.matched;
    sum += d * d;
    errors.max_error_m = std::max(errors.max_error_m, d);
  }
  errors.rmse_m = errors.matched > 0 ? std::sqrt(sum / static_cast<double>(errors.matched)) : 0.0;
  return errors;
}

TrajectoryErrors evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth) {
  TrajectoryErrors errors;
  double sum = 0.0;
  double heading_sum = 0.0;
  for (const StampedPose2& pose : estimate) {
    const auto actual = pose_at(truth, pose.timestamp_s, 1e-3);
    if (!actual) continue;
    const double e = (pose.pose.translation() - actual->translation()).norm();
    const double h = normalize_angle(pose.pose.theta() - actual->theta());
    ++errors.poses;
    sum += e * e;
    heading_sum += h * h;
    errors.max_m = std::max(errors.max_m, e);
    errors.final_m = e;
  }
  if (errors.poses > 0) {
    errors.rmse_m = std::sqrt(sum / static_cast<double>(errors.poses));
    errors.heading_rmse_deg =
        rad_to_deg(std::sqrt(heading_sum / static_cast<double>(errors.poses)));
  }
  return errors;
}

}  // namespace laserslam

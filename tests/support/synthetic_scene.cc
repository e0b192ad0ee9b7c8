#include "support/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/geometry/angle.h"

namespace laserslam::testing {

void SyntheticScene::add_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  segments_.push_back({a, b});
}

void SyntheticScene::add_polyline(const std::vector<Eigen::Vector2d>& points, bool closed) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) add_segment(points[i], points[i + 1]);
  if (closed && points.size() > 2) add_segment(points.back(), points.front());
}

void SyntheticScene::add_box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  add_polyline({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, true);
}

void SyntheticScene::add_circle(const Eigen::Vector2d& center, double radius_m) {
  circles_.push_back({center, radius_m});
}

std::optional<double> SyntheticScene::cast(const Eigen::Vector2d& origin, double angle_rad,
                                           double max_range_m) const {
  const Eigen::Vector2d d(std::cos(angle_rad), std::sin(angle_rad));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments_) {
    const Eigen::Vector2d e = s.b - s.a;
    const double denominator = d.x() * e.y() - d.y() * e.x();
    if (std::abs(denominator) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;
    const double u = (w.x() * d.y() - w.y() * d.x()) / denominator;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  for (const auto& c : circles_) {
    const Eigen::Vector2d w = origin - c.center;
    const double b = w.dot(d);
    const double discriminant = b * b - (w.squaredNorm() - c.radius_m * c.radius_m);
    if (discriminant < 0.0) continue;
    const double t = -b - std::sqrt(discriminant);
    if (t > 1e-9) best = std::min(best, t);
  }
  if (best > max_range_m) return std::nullopt;
  return best;
}

LaserScan SyntheticScene::scan(const Pose2& laser_pose, const LaserSpec& spec, Rng& rng,
                               double timestamp_s) const {
  LaserScan scan;
  scan.timestamp_s = timestamp_s;
  const auto beams = static_cast<std::size_t>(std::lround(spec.fov_deg / spec.increment_deg)) + 1;
  scan.angle_increment_rad = deg_to_rad(spec.increment_deg);
  scan.angle_min_rad = -deg_to_rad(spec.fov_deg) / 2.0;
  scan.range_min_m = 0.05;
  scan.range_max_m = spec.range_max_m;
  scan.ranges_m.resize(beams);
  for (std::size_t i = 0; i < beams; ++i) {
    const double angle = laser_pose.theta() + scan.angle(i);
    const auto range = cast(laser_pose.translation(), angle, spec.range_max_m);
    const double noise = spec.range_noise_m * standard_normal(rng);
    scan.ranges_m[i] = range ? static_cast<float>(std::max(0.06, *range + noise))
                             : static_cast<float>(spec.range_max_m);
  }
  scan.laser_pose = laser_pose;
  return scan;
}

double SyntheticScene::clearance(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments_) {
    const Eigen::Vector2d e = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(e) / std::max(e.squaredNorm(), 1e-18), 0.0, 1.0);
    best = std::min(best, (s.a + t * e - p).norm());
  }
  for (const auto& c : circles_) best = std::min(best, (p - c.center).norm() - c.radius_m);
  return best;
}

bool SyntheticScene::collides(const Eigen::Vector2d& center, double radius_m) const {
  return clearance(center) < radius_m;
}

}  // namespace laserslam::testing

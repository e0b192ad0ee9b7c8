#include "support/synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/common/random.h"
#include "laserslam/geometry/angle.h"

namespace laserslam::testing {
namespace {

// Walls lie on the centres of 5 cm cells (x.x25), not on their borders: hits on a border split
// between two rows of cells and make a jagged wall (a limit of any grid matcher).
constexpr double kOnCellCentre = 0.025;

void add_box(std::vector<Segment>& segments, double x0, double y0, double x1, double y1) {
  x0 += kOnCellCentre;
  y0 += kOnCellCentre;
  x1 += kOnCellCentre;
  y1 += kOnCellCentre;
  segments.push_back({{x0, y0}, {x1, y0}});
  segments.push_back({{x1, y0}, {x1, y1}});
  segments.push_back({{x1, y1}, {x0, y1}});
  segments.push_back({{x0, y1}, {x0, y0}});
}

}  // namespace

SyntheticWorld SyntheticWorld::office_loop() {
  std::vector<Segment> s;
  add_box(s, 0.0, 0.0, 18.0, 12.0);  // outer walls
  add_box(s, 2.0, 2.0, 16.0, 10.0);  // the block the corridor runs around
  // Features on the walls, spaced irregularly so that no two stretches look alike.
  const double bottom[] = {1.3, 4.1, 5.0, 8.7, 12.2, 14.9};
  for (double x : bottom) add_box(s, x, 0.0, x + 0.35, 0.3);
  const double bottom_inner[] = {3.2, 6.6, 10.1, 13.0};
  for (double x : bottom_inner) add_box(s, x, 1.75, x + 0.5, 2.0);
  const double top[] = {2.5, 6.0, 7.1, 11.4, 15.3};
  for (double x : top) add_box(s, x, 11.7, x + 0.4, 12.0);
  const double top_inner[] = {4.4, 9.0, 12.7};
  for (double x : top_inner) add_box(s, x, 10.0, x + 0.3, 10.25);
  const double right[] = {2.2, 5.5, 6.3, 9.4};
  for (double y : right) add_box(s, 17.7, y, 18.0, y + 0.4);
  const double left[] = {3.1, 7.8, 8.6};
  for (double y : left) add_box(s, 0.0, y, 0.3, y + 0.35);
  add_box(s, 16.0, 4.5, 16.3, 5.1);
  add_box(s, 1.7, 6.0, 2.0, 6.8);
  // A diagonal cabinet in two corners.
  s.push_back({{17.025, 0.025}, {18.025, 1.025}});
  s.push_back({{0.025, 11.225}, {0.825, 12.025}});
  return SyntheticWorld(std::move(s));
}

SyntheticWorld SyntheticWorld::corridor(double length_m, double width_m) {
  const double h = 0.5 * width_m;
  return SyntheticWorld(
      {{{-0.5 * length_m, -h}, {0.5 * length_m, -h}}, {{-0.5 * length_m, h}, {0.5 * length_m, h}}});
}

double SyntheticWorld::cast(const Eigen::Vector2d& origin, double angle_rad,
                            double range_max_m) const {
  const Eigen::Vector2d direction(std::cos(angle_rad), std::sin(angle_rad));
  double best = range_max_m;
  for (const Segment& segment : segments_) {
    const Eigen::Vector2d e = segment.b - segment.a;
    const double denominator = direction.x() * e.y() - direction.y() * e.x();
    if (std::abs(denominator) < 1e-12) continue;
    const Eigen::Vector2d w = segment.a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;  // along the ray
    const double u =
        (w.x() * direction.y() - w.y() * direction.x()) / denominator;  // along the segment
    if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return best;
}

LaserScan SyntheticWorld::scan(const Pose2& laser_pose, const ScanGeometry& geometry,
                               double range_noise_m, std::uint64_t seed, double timestamp_s) const {
  LaserScan scan;
  scan.timestamp_s = timestamp_s;
  scan.angle_min_rad = geometry.angle_min_rad;
  scan.angle_increment_rad = geometry.angle_increment_rad;
  scan.range_max_m = geometry.range_max_m;
  Rng rng = make_rng(seed, 0);
  for (std::size_t i = 0; i < geometry.beams; ++i) {
    const double range =
        cast(laser_pose.translation(), laser_pose.theta() + scan.angle(i), geometry.range_max_m);
    const double noisy = range >= geometry.range_max_m
                             ? geometry.range_max_m
                             : range + range_noise_m * standard_normal(rng);
    scan.ranges_m.push_back(static_cast<float>(noisy));
  }
  return scan;
}

SyntheticLog drive(const SyntheticWorld& world, const std::vector<Eigen::Vector2d>& waypoints,
                   bool loop, const DriveOptions& options) {
  std::vector<Pose2> truth;
  std::vector<Eigen::Vector2d> path = waypoints;
  if (loop) path.push_back(waypoints.front());
  const auto heading = [&](std::size_t i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    return std::atan2(d.y(), d.x());
  };
  Pose2 pose(path.front(), heading(0));
  truth.push_back(pose);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    // Turn on the spot towards the next waypoint, then drive to it.
    const double target = heading(i);
    double turn = normalize_angle(target - pose.theta());
    while (std::abs(turn) > 1e-9) {
      const double step = std::clamp(turn, -options.rotation_step_rad, options.rotation_step_rad);
      pose = Pose2(pose.translation(), pose.theta() + step);
      truth.push_back(pose);
      turn -= step;
    }
    const double length = (path[i + 1] - path[i]).norm();
    const int steps = static_cast<int>(std::ceil(length / options.step_m));
    for (int k = 1; k <= steps; ++k) {
      pose = Pose2(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / steps), target);
      truth.push_back(pose);
    }
  }
  SyntheticLog log;
  Rng rng = make_rng(options.seed, 1);
  Pose2 odometry = truth.front();
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) {
      const Pose2 delta = Pose2::between(truth[k - 1], truth[k]);
      const double distance = delta.translation().norm();
      const double sigma_t = options.odometry_translation_noise * distance;
      const double sigma_r = options.odometry_rotation_noise * std::abs(delta.theta()) +
                             options.odometry_rotation_noise_per_m * distance;
      const double n0 = standard_normal(rng);
      const double n1 = standard_normal(rng);
      const double n2 = standard_normal(rng);
      odometry = odometry * Pose2(delta.x() * options.odometry_translation_scale + sigma_t * n0,
                                  delta.y() * options.odometry_translation_scale + sigma_t * n1,
                                  delta.theta() * options.odometry_rotation_scale + sigma_r * n2);
    }
    const double t = static_cast<double>(k) * options.scan_period_s;
    LaserScan scan = world.scan(truth[k], options.geometry, options.range_noise_m,
                                derive_seed(options.seed, 1000 + k), t);
    scan.odometry_pose = odometry;
    scan.laser_pose = odometry;
    log.scans.push_back(std::move(scan));
    log.truth.push_back({t, truth[k]});
    log.odometry.push_back({t, odometry});
  }
  return log;
}

SyntheticLog office_loop_log(const DriveOptions& options, double extra_m) {
  std::vector<Eigen::Vector2d> waypoints = {
      {1.0, 1.0}, {17.0, 1.0}, {17.0, 11.0}, {1.0, 11.0}, {1.0, 1.0}};
  if (extra_m > 0.0) waypoints.push_back({1.0 + extra_m, 1.0});
  return drive(SyntheticWorld::office_loop(), waypoints, false, options);
}

VectorSource::VectorSource(const std::vector<LaserScan>& scans, std::string name)
    : name_(std::move(name)) {
  for (const auto& scan : scans) measurements_.emplace_back(scan);
}

std::optional<Measurement> VectorSource::next() {
  if (next_ >= measurements_.size()) return std::nullopt;
  return measurements_[next_++];
}

double VectorSource::fraction_consumed() const {
  return measurements_.empty()
             ? 1.0
             : static_cast<double>(next_) / static_cast<double>(measurements_.size());
}

double rms_error_m(const Trajectory& estimate, const Trajectory& truth) {
  const Pose2 align = truth.front().pose * estimate.front().pose.inverse();
  double sum = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    sum += ((align * estimate[i].pose).translation() - truth[i].pose.translation()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(estimate.size()));
}

double aligned_rms_error_m(const Trajectory& estimate, const Trajectory& truth) {
  const auto n = static_cast<double>(estimate.size());
  Eigen::Vector2d mean_e = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean_t = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    mean_e += estimate[i].pose.translation() / n;
    mean_t += truth[i].pose.translation() / n;
  }
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Vector2d e = estimate[i].pose.translation() - mean_e;
    const Eigen::Vector2d t = truth[i].pose.translation() - mean_t;
    sxx += e.dot(t);
    sxy += e.x() * t.y() - e.y() * t.x();
  }
  const Pose2 rotation(0.0, 0.0, std::atan2(sxy, sxx));
  double sum = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Vector2d aligned = rotation * (estimate[i].pose.translation() - mean_e) + mean_t;
    sum += (aligned - truth[i].pose.translation()).squaredNorm();
  }
  return std::sqrt(sum / n);
}

}  // namespace laserslam::testing

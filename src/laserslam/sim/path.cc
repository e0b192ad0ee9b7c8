#include "laserslam/sim/path.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace laserslam {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double heading_of(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

}  // namespace

SmoothPath::SmoothPath(const std::vector<Eigen::Vector2d>& waypoints, double corner_radius_m) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& p : waypoints) {
    if (points.empty() || (p - points.back()).norm() > 1e-9) points.push_back(p);
  }
  if (points.size() < 2) throw std::invalid_argument("SmoothPath needs two distinct waypoints");
  const auto add_line = [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    if (length <= 1e-12) return;
    pieces_.push_back({length_m_, length, a, heading_of(b - a), 0.0, 0.0, Eigen::Vector2d::Zero()});
    length_m_ += length;
  };
  Eigen::Vector2d cursor = points.front();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d in = points[i] - points[i - 1];
    const Eigen::Vector2d out = points[i + 1] - points[i];
    const Eigen::Vector2d u1 = in.normalized();
    const Eigen::Vector2d u2 = out.normalized();
    const double turn = std::atan2(cross(u1, u2), u1.dot(u2));
    if (std::abs(turn) < 1e-9 || corner_radius_m <= 0.0) {
      continue;
    }
    const double half_tan = std::tan(0.5 * std::abs(turn));
    // The arc may use at most half of each adjacent segment.
    const double tangent =
        std::min({corner_radius_m * half_tan, 0.5 * in.norm(), 0.5 * out.norm()});
    const double radius = tangent / half_tan;
    const Eigen::Vector2d a = points[i] - tangent * u1;
    const Eigen::Vector2d b = points[i] + tangent * u2;
    add_line(cursor, a);
    const double sign = turn > 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d left(-u1.y(), u1.x());
    const double arc_length = radius * std::abs(turn);
    pieces_.push_back(
        {length_m_, arc_length, a, heading_of(u1), radius, sign, a + sign * radius * left});
    length_m_ += arc_length;
    cursor = b;
  }
  add_line(cursor, points.back());
}

const SmoothPath::Piece& SmoothPath::piece_at(double s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const Piece& p) { return value < p.s0; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

Eigen::Vector2d SmoothPath::position(double s) const {
  const double clamped = std::clamp(s, 0.0, length_m_);
  const Piece& p = piece_at(clamped);
  const double local = std::min(clamped - p.s0, p.length);
  if (p.radius == 0.0) {
    return p.start + local * Eigen::Vector2d(std::cos(p.heading0), std::sin(p.heading0));
  }
  const double h = p.heading0 + p.turn_sign * local / p.radius;
  return p.center + p.turn_sign * p.radius * Eigen::Vector2d(std::sin(h), -std::cos(h));
}

double SmoothPath::heading(double s) const {
  const double clamped = std::clamp(s, 0.0, length_m_);
  const Piece& p = piece_at(clamped);
  if (p.radius == 0.0) return p.heading0;
  const double local = std::min(clamped - p.s0, p.length);
  return p.heading0 + p.turn_sign * local / p.radius;
}

SpeedProfile::SpeedProfile(double length_m, double cruise_speed_mps, double ramp_time_s)
    : length_(length_m), speed_(cruise_speed_mps), ramp_(ramp_time_s) {
  if (!(length_m >= 0.0 && cruise_speed_mps > 0.0 && ramp_time_s > 0.0)) {
    throw std::invalid_argument("SpeedProfile: bad length, speed or ramp");
  }
  // Too short to reach cruise speed: ramp up and straight down again.
  if (length_ < speed_ * ramp_) speed_ = length_ / ramp_;
  duration_s_ = speed_ > 0.0 ? length_ / speed_ + ramp_ : 0.0;
}

double SpeedProfile::distance(double t) const {
  if (duration_s_ <= 0.0 || t <= 0.0) return 0.0;
  if (t >= duration_s_) return length_;
  constexpr double kPi = std::numbers::pi;
  const auto ramp_distance = [this](double tau) {
    return 0.5 * speed_ * (tau - ramp_ / kPi * std::sin(kPi * tau / ramp_));
  };
  if (t < ramp_) return ramp_distance(t);
  if (t > duration_s_ - ramp_) return length_ - ramp_distance(duration_s_ - t);
  return 0.5 * speed_ * ramp_ + speed_ * (t - ramp_);
}

double SpeedProfile::speed(double t) const {
  if (duration_s_ <= 0.0 || t <= 0.0 || t >= duration_s_) return 0.0;
  constexpr double kPi = std::numbers::pi;
  const auto ramp_speed = [this](double tau) {
    return 0.5 * speed_ * (1.0 - std::cos(kPi * tau / ramp_));
  };
  if (t < ramp_) return ramp_speed(t);
  if (t > duration_s_ - ramp_) return ramp_speed(duration_s_ - t);
  return speed_;
}

}  // namespace laserslam

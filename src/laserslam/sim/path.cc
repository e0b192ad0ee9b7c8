#include "laserslam/sim/path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace laserslam {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double heading_of(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

constexpr int kTurnSamples = 65;

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kNodes = {0.0, -0.5384693101056831, 0.5384693101056831,
                                          -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kWeights = {0.5688888888888889, 0.4786286704993665,
                                            0.4786286704993665, 0.2369268850561891,
                                            0.2369268850561891};

}  // namespace

double SmoothPath::turn_heading(const Piece& p, double local) {
  const double u = std::clamp(local / p.length, 0.0, 1.0);
  return p.heading0 + p.turn * u * u * (3.0 - 2.0 * u);
}

Eigen::Vector2d SmoothPath::integrate(const Piece& p, double from, double to) {
  // ∫ (cos h, sin h) ds over [from, to], split in 4 for accuracy well below a micrometre.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const int parts = 4;
  const double width = (to - from) / parts;
  for (int k = 0; k < parts; ++k) {
    const double mid = from + (k + 0.5) * width;
    for (std::size_t i = 0; i < kNodes.size(); ++i) {
      const double h = turn_heading(p, mid + 0.5 * width * kNodes[i]);
      sum += 0.5 * width * kWeights[i] * Eigen::Vector2d(std::cos(h), std::sin(h));
    }
  }
  return sum;
}

SmoothPath::SmoothPath(const std::vector<Eigen::Vector2d>& waypoints, double min_turn_radius_m) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& p : waypoints) {
    if (points.empty() || (p - points.back()).norm() > 1e-9) points.push_back(p);
  }
  if (points.size() < 2) throw std::invalid_argument("SmoothPath needs two distinct waypoints");
  const auto add_line = [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    if (length <= 1e-12) return;
    pieces_.push_back({length_m_, length, a, heading_of(b - a), 0.0, {}});
    length_m_ += length;
  };
  Eigen::Vector2d cursor = points.front();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d in = points[i] - points[i - 1];
    const Eigen::Vector2d out = points[i + 1] - points[i];
    const Eigen::Vector2d u1 = in.normalized();
    const Eigen::Vector2d u2 = out.normalized();
    const double turn = std::atan2(cross(u1, u2), u1.dot(u2));
    if (std::abs(turn) < 1e-9 || min_turn_radius_m <= 0.0) continue;
    // A smoothstep turn of length L has peak curvature 1.5 |turn| / L; its chord, for L = 1,
    // lies along the bisector, and the corner point sits `tangent` before and after it.
    Piece unit{0.0, 1.0, Eigen::Vector2d::Zero(), heading_of(u1), turn, {}};
    const double chord_per_length = integrate(unit, 0.0, 1.0).norm();
    const double tangent_per_length = chord_per_length / (2.0 * std::cos(0.5 * turn));
    double length = 1.5 * std::abs(turn) * min_turn_radius_m;
    const double max_tangent = 0.5 * std::min(in.norm(), out.norm());
    length = std::min(length, max_tangent / tangent_per_length);
    const double tangent = length * tangent_per_length;
    const Eigen::Vector2d a = points[i] - tangent * u1;
    add_line(cursor, a);
    Piece piece{length_m_, length, a, heading_of(u1), turn, {}};
    piece.samples.push_back(a);
    for (int k = 1; k < kTurnSamples; ++k) {
      const double from = length * (k - 1) / (kTurnSamples - 1);
      const double to = length * k / (kTurnSamples - 1);
      piece.samples.push_back(piece.samples.back() + integrate(piece, from, to));
    }
    cursor = piece.samples.back();
    pieces_.push_back(std::move(piece));
    length_m_ += length;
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
  const double local = std::clamp(clamped - p.s0, 0.0, p.length);
  if (p.turn == 0.0) {
    return p.start + local * Eigen::Vector2d(std::cos(p.heading0), std::sin(p.heading0));
  }
  const double step = p.length / (kTurnSamples - 1);
  const auto k = std::min(static_cast<std::size_t>(local / step), p.samples.size() - 1);
  return p.samples[k] + integrate(p, static_cast<double>(k) * step, local);
}

double SmoothPath::heading(double s) const {
  const double clamped = std::clamp(s, 0.0, length_m_);
  const Piece& p = piece_at(clamped);
  if (p.turn == 0.0) return p.heading0;
  return turn_heading(p, clamped - p.s0);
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

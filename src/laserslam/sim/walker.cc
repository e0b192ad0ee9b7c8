#include "laserslam/sim/walker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSharpTurnRad = 120.0 * kPi / 180.0;
constexpr std::array<double, 3> kHeadWeights = {0.5, 0.3, 0.2};
constexpr std::array<double, 3> kHeadFrequencyFactors = {0.5, 1.0, 1.7};

}  // namespace

void WalkerOptions::validate() const {
  require_positive(speed_mps, "speed_mps");
  require(speed_mps <= 3.0, "speed_mps", "must be <= 3 (walking)");
  require_in_range(speed_variation, 0.0, 0.5, "speed_variation");
  require_positive(step_frequency_hz, "step_frequency_hz");
  require_in_range(head_height_m, 0.1, 2.5, "head_height_m");
  require_in_range(bob_amplitude_m, 0.0, 0.2, "bob_amplitude_m");
  require_in_range(sway_amplitude_m, 0.0, 0.2, "sway_amplitude_m");
  for (const auto& [value, key] :
       {std::pair{gait_roll_deg, "gait_roll_deg"}, std::pair{gait_pitch_deg, "gait_pitch_deg"},
        std::pair{gait_yaw_deg, "gait_yaw_deg"}, std::pair{head_yaw_deg, "head_yaw_deg"},
        std::pair{head_pitch_deg, "head_pitch_deg"}, std::pair{head_roll_deg, "head_roll_deg"}}) {
    require_in_range(value, 0.0, 60.0, key);
  }
  require_positive(head_motion_frequency_hz, "head_motion_frequency_hz");
  require_in_range(head_pitch_offset_deg, -45.0, 45.0, "head_pitch_offset_deg");
  require_non_negative(pause_s, "pause_s");
  require_in_range(look_around_deg, 0.0, 120.0, "look_around_deg");
  require_positive(turn_rate_deg_s, "turn_rate_deg_s");
  require_non_negative(turn_radius_m, "turn_radius_m");
  require_positive(ramp_time_s, "ramp_time_s");
  require_non_negative(start_pause_s, "start_pause_s");
  require_non_negative(end_pause_s, "end_pause_s");
}

namespace {

// The route split into legs at stops (ends, requested stops, sharp corners), with the pause
// after each leg.
struct RouteLegs {
  std::vector<std::vector<Eigen::Vector2d>> points{1};
  std::vector<double> pauses_s;
};

RouteLegs split_at_stops(const std::vector<WalkWaypoint>& route, double end_pause_s) {
  RouteLegs legs;
  for (std::size_t i = 0; i < route.size(); ++i) {
    legs.points.back().push_back(route[i].position);
    bool stop = route[i].stop;
    if (i > 0 && i + 1 < route.size()) {
      const Eigen::Vector2d in = route[i].position - route[i - 1].position;
      const Eigen::Vector2d out = route[i + 1].position - route[i].position;
      const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
      stop = stop || std::abs(turn) > kSharpTurnRad;
    }
    if (i > 0 && i + 1 < route.size() && stop) {
      legs.pauses_s.push_back(route[i].pause_s);
      legs.points.push_back({route[i].position});
    }
  }
  legs.pauses_s.push_back(end_pause_s);
  return legs;
}

}  // namespace

WalkerMotion::WalkerMotion(const std::vector<WalkWaypoint>& route, const WalkerOptions& options,
                           Rng rng, double start_time_s)
    : options_(options),
      start_time_s_(start_time_s),
      nominal_step_m_(options.speed_mps / options.step_frequency_hz) {
  options_.validate();
  if (route.size() < 2) throw ConfigError("route", "a walk needs at least two waypoints");
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < 3; ++i) {
      head_frequency_hz_[axis][i] = options_.head_motion_frequency_hz * kHeadFrequencyFactors[i] *
                                    (0.9 + 0.2 * uniform01(rng));
      head_phase_rad_[axis][i] = 2.0 * kPi * uniform01(rng);
    }
  }
  const RouteLegs route_legs = split_at_stops(route, options_.end_pause_s);
  std::vector<SmoothPath> paths;
  for (const auto& points : route_legs.points) paths.emplace_back(points, options_.turn_radius_m);
  double t = start_time_s_;
  double phase = 0.0;
  t = add_stand(t, phase, paths.front().position(0.0), paths.front().start_heading(),
                paths.front().start_heading(), options_.start_pause_s, false);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const double speed =
        options_.speed_mps * (1.0 + options_.speed_variation * (2.0 * uniform01(rng) - 1.0));
    const double frequency = options_.step_frequency_hz * std::sqrt(speed / options_.speed_mps);
    const SpeedProfile profile(paths[k].length_m(), speed, options_.ramp_time_s);
    legs_.push_back({t, paths[k], profile, phase, speed / frequency});
    t += profile.duration_s();
    phase += 2.0 * kPi * paths[k].length_m() / legs_.back().step_length_m;
    path_length_m_ += paths[k].length_m();
    const double next_heading =
        k + 1 < paths.size() ? paths[k + 1].start_heading() : paths[k].end_heading();
    t = add_stand(t, phase, paths[k].position(paths[k].length_m()), paths[k].end_heading(),
                  next_heading, route_legs.pauses_s[k],
                  options_.look_around && k + 1 < paths.size());
  }
  end_time_s_ = t;
}

double WalkerMotion::add_stand(double t, double phase, const Eigen::Vector2d& at, double from,
                               double to, double pause_s, bool look) {
  const double delta = normalize_angle(to - from);
  // Smoothstep turns peak at 1.5 × the mean rate.
  const double turn_s = 1.5 * std::abs(delta) / deg_to_rad(options_.turn_rate_deg_s);
  const double duration = std::max(turn_s, pause_s);
  stands_.push_back({t, t + duration, at, from, from + delta, turn_s, phase, look});
  return t + duration;
}

WalkerMotion::BodyState WalkerMotion::body(double t) const {
  // Find the leg or stand covering t; stands and legs alternate: stand, leg, stand, ...
  const auto stand_after =
      std::upper_bound(stands_.begin(), stands_.end(), t,
                       [](double time, const Stand& s) { return time < s.start_s; });
  const Stand* stand = stand_after == stands_.begin() ? &stands_.front() : &*(stand_after - 1);
  if (t < stand->end_s || stand == &stands_.back()) {
    const double local = std::clamp(t - stand->start_s, 0.0, stand->end_s - stand->start_s);
    BodyState state{stand->position, stand->heading1, 0.0, stand->phase, 0.0, 1.0, 0.0};
    if (stand->turn_s > 0.0) {
      state.heading =
          stand->heading0 + (stand->heading1 - stand->heading0) * smoothstep(local / stand->turn_s);
    }
    const double look_span = stand->end_s - stand->start_s - stand->turn_s;
    if (stand->look_around && look_span > 1.0 && local > stand->turn_s) {
      // One sweep left then right, starting and ending at rest: sin(2πu)·sin(πu).
      const double u = (local - stand->turn_s) / look_span;
      state.look_yaw =
          deg_to_rad(options_.look_around_deg) * std::sin(2.0 * kPi * u) * std::sin(kPi * u);
    }
    return state;
  }
  const std::size_t index = static_cast<std::size_t>(stand - &stands_.front());
  const Leg& leg = legs_[std::min(index, legs_.size() - 1)];
  const double local = t - leg.start_s;
  const double s = leg.profile.distance(local);
  const double speed = leg.profile.speed(local);
  return {leg.path.position(s),
          leg.path.heading(s),
          speed,
          leg.phase0 + 2.0 * kPi * s / leg.step_length_m,
          speed / leg.profile.cruise_speed_mps(),
          leg.step_length_m / nominal_step_m_,
          0.0};
}

double WalkerMotion::free_head(int axis, double t) const {
  double value = 0.0;
  for (int i = 0; i < 3; ++i) {
    value += kHeadWeights[static_cast<std::size_t>(i)] *
             std::sin(2.0 * kPi * head_frequency_hz_[axis][i] * (t - start_time_s_) +
                      head_phase_rad_[axis][i]);
  }
  return value;
}

Eigen::Isometry3d WalkerMotion::base_pose(double t) const {
  const BodyState b = body(t);
  const double w = b.gait_weight * b.step_scale;
  const Eigen::Vector2d left(-std::sin(b.heading), std::cos(b.heading));
  const Eigen::Vector2d xy =
      b.position + options_.sway_amplitude_m * w * std::sin(0.5 * b.gait_phase) * left;
  const double z = options_.head_height_m + options_.bob_amplitude_m * w * std::cos(b.gait_phase);
  Attitude attitude;
  attitude.yaw_rad = b.heading + b.look_yaw +
                     deg_to_rad(options_.gait_yaw_deg) * w * std::sin(0.5 * b.gait_phase) +
                     deg_to_rad(options_.head_yaw_deg) * free_head(0, t);
  attitude.pitch_rad = deg_to_rad(options_.head_pitch_offset_deg) +
                       deg_to_rad(options_.gait_pitch_deg) * w * std::sin(b.gait_phase) +
                       deg_to_rad(options_.head_pitch_deg) * free_head(1, t);
  attitude.roll_rad = deg_to_rad(options_.gait_roll_deg) * w * std::sin(0.5 * b.gait_phase) +
                      deg_to_rad(options_.head_roll_deg) * free_head(2, t);
  return make_transform({xy.x(), xy.y(), z}, attitude);
}

Eigen::Vector2d WalkerMotion::body_position(double t) const { return body(t).position; }
double WalkerMotion::body_heading(double t) const { return body(t).heading; }
double WalkerMotion::walking_speed(double t) const { return body(t).speed; }

std::vector<double> WalkerMotion::pass_times(const Eigen::Vector2d& point, double radius_m) const {
  constexpr double kStep = 0.02;
  std::vector<double> passes;
  const auto distance = [&](double t) { return (body_position(t) - point).norm(); };
  bool inside = false;
  double best_t = 0.0;
  double best_d = 0.0;
  for (double t = start_time_s_; t <= end_time_s_ + 0.5 * kStep; t += kStep) {
    const double d = distance(t);
    if (d < radius_m) {
      if (!inside || d < best_d) {
        best_t = t;
        best_d = d;
      }
      inside = true;
    } else if (inside) {
      inside = false;
      passes.push_back(best_t);
    }
  }
  if (inside) passes.push_back(best_t);
  // Closest approach to well below a millisecond (golden-section search around the sample).
  for (double& t : passes) {
    double lo = std::max(start_time_s_, t - kStep);
    double hi = std::min(end_time_s_, t + kStep);
    for (int i = 0; i < 40; ++i) {
      const double m1 = lo + (hi - lo) * 0.381966;
      const double m2 = hi - (hi - lo) * 0.381966;
      if (distance(m1) <= distance(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    t = 0.5 * (lo + hi);
  }
  return passes;
}

}  // namespace laserslam

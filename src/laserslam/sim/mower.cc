#include "laserslam/sim/mower.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/sim/path.h"

namespace laserslam {

void MowerOptions::validate() const {
  require_positive(speed_mps, "speed_mps");
  require(speed_mps <= 3.0, "speed_mps", "must be <= 3");
  require_positive(turn_rate_deg_s, "turn_rate_deg_s");
  require_positive(ramp_time_s, "ramp_time_s");
  for (const double tilt : tilt_steps_deg) {
    require(tilt > -90.0 && tilt < 90.0, "tilt_steps_deg",
            "each tilt must be in (-90, 90) degrees");
  }
  require_positive(tilt_rate_deg_s, "tilt_rate_deg_s");
  require_non_negative(settle_s, "settle_s");
  require_non_negative(start_pause_s, "start_pause_s");
}

MowerMotion::MowerMotion(const std::vector<Eigen::Vector2d>& points, const MowerOptions& options,
                         double scan_period_s, double start_time_s)
    : options_(options), start_time_s_(start_time_s) {
  options_.validate();
  if (points.empty()) throw ConfigError("scan_points", "the mower needs at least one scan point");
  Cursor at{start_time_s_, points.size() > 1 ? std::atan2(points[1].y() - points[0].y(),
                                                          points[1].x() - points[0].x())
                                             : 0.0};
  phases_.push_back({at.t, at.t + options_.start_pause_s, points.front(), points.front(),
                     at.heading, at.heading, 0.0});
  at.t += options_.start_pause_s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) at = drive(points[i - 1], points[i], scan_period_s, at);
    const double arrival = at.t;
    at.t = scan_at_point(i, scan_period_s, at.t);
    phases_.push_back({arrival, at.t, points[i], points[i], at.heading, at.heading, 0.0});
  }
  end_time_s_ = at.t;
}

MowerMotion::Cursor MowerMotion::drive(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                       double scan_period_s, Cursor at) {
  const double length = (to - from).norm();
  if (length <= 1e-9) return at;
  const double target = std::atan2(to.y() - from.y(), to.x() - from.x());
  const double delta = normalize_angle(target - at.heading);
  if (std::abs(delta) > 1e-9) {  // turn on the spot first
    const double duration = 1.5 * std::abs(delta) / deg_to_rad(options_.turn_rate_deg_s);
    phases_.push_back({at.t, at.t + duration, from, from, at.heading, at.heading + delta, 0.0});
    at.t += duration;
    at.heading += delta;
  }
  const SpeedProfile profile(length, options_.speed_mps, options_.ramp_time_s);
  phases_.push_back(
      {at.t, at.t + profile.duration_s(), from, to, at.heading, at.heading, options_.speed_mps});
  if (options_.scan_while_driving) {
    for (double ts = at.t + scan_period_s; ts < at.t + profile.duration_s(); ts += scan_period_s) {
      scans_.push_back({ts, 0.0, std::numeric_limits<std::size_t>::max()});
    }
  }
  at.t += profile.duration_s();
  path_length_m_ += length;
  return at;
}

// At scan point i: settle, scan level, then each tilt step, then back to level. Returns the
// time the gimbal is level again.
double MowerMotion::scan_at_point(std::size_t i, double scan_period_s, double t) {
  const double tilt_rate = deg_to_rad(options_.tilt_rate_deg_s);
  double tilt = 0.0;
  t += options_.settle_s;
  scans_.push_back({t, 0.0, i});
  t += scan_period_s;
  for (const double step_deg : options_.tilt_steps_deg) {
    const double target = deg_to_rad(step_deg);
    const double move = 1.5 * std::abs(target - tilt) / tilt_rate;
    tilts_.push_back({t, t + move, tilt, target});
    t += move + options_.settle_s;
    tilt = target;
    scans_.push_back({t, tilt, i});
    t += scan_period_s;
  }
  if (tilt != 0.0) {
    const double move = 1.5 * std::abs(tilt) / tilt_rate;
    tilts_.push_back({t, t + move, tilt, 0.0});
    t += move;
  }
  return t;
}

Pose2 MowerMotion::planar_pose(double t) const {
  const auto after = std::upper_bound(phases_.begin(), phases_.end(), t,
                                      [](double time, const Phase& p) { return time < p.start_s; });
  const Phase& p = after == phases_.begin() ? phases_.front() : *(after - 1);
  const double duration = p.end_s - p.start_s;
  const double local = std::clamp(t - p.start_s, 0.0, duration);
  if (p.speed > 0.0) {
    const double length = (p.to - p.from).norm();
    const SpeedProfile profile(length, p.speed, options_.ramp_time_s);
    const Eigen::Vector2d at = p.from + profile.distance(local) / length * (p.to - p.from);
    return {at, p.heading0};
  }
  const double u = duration > 0.0 ? local / duration : 1.0;
  return {p.from, p.heading0 + (p.heading1 - p.heading0) * smoothstep(u)};
}

Eigen::Isometry3d MowerMotion::base_pose(double t) const { return to_isometry(planar_pose(t)); }

double MowerMotion::gimbal_tilt_rad(double t) const {
  const auto after =
      std::upper_bound(tilts_.begin(), tilts_.end(), t,
                       [](double time, const TiltMove& m) { return time < m.start_s; });
  if (after == tilts_.begin()) return 0.0;
  const TiltMove& m = *(after - 1);
  if (t >= m.end_s) return m.to_rad;
  return m.from_rad + (m.to_rad - m.from_rad) * smoothstep((t - m.start_s) / (m.end_s - m.start_s));
}

}  // namespace laserslam

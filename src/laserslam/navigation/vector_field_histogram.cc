#include "laserslam/navigation/vector_field_histogram.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void VfhOptions::validate() const {
  require_in_range(sector_deg, 0.5, 45.0, "sector_deg");
  require(std::abs(std::remainder(360.0, sector_deg)) < 1e-9, "sector_deg", "must divide 360");
  require_positive(window_radius_m, "window_radius_m");
  require_in_range(smoothing_sectors, 0, 20, "smoothing_sectors");
  require_positive(threshold, "threshold");
  require_in_range(threshold_low, 0.0, 1.0, "threshold_low");
  require_in_range(threshold_high, 0.0, 1.0, "threshold_high");
  require(threshold_low <= threshold_high, "threshold_low", "must be <= threshold_high");
  require_positive(robot_radius_m, "robot_radius_m");
  require_non_negative(safety_distance_m, "safety_distance_m");
  require_in_range(wide_valley_sectors, 1, 360, "wide_valley_sectors");
  require_non_negative(target_weight, "target_weight");
  require_non_negative(heading_weight, "heading_weight");
  require_non_negative(previous_weight, "previous_weight");
  require_positive(max_speed_mps, "max_speed_mps");
  require_positive(speed_density_limit, "speed_density_limit");
  require_positive(max_turn_rate_radps, "max_turn_rate_radps");
  require_positive(turn_gain, "turn_gain");
  require_in_range(turn_in_place_deg, 0.0, 180.0, "turn_in_place_deg");
  require_positive(max_deceleration_mps2, "max_deceleration_mps2");
  require_non_negative(stop_margin_m, "stop_margin_m");
  require_positive(slow_down_clearance_m, "slow_down_clearance_m");
}

VectorFieldHistogram::VectorFieldHistogram(VfhOptions options)
    : options_((options.validate(), options)),
      sectors_(static_cast<std::size_t>(std::lround(360.0 / options_.sector_deg))),
      sector_rad_(deg_to_rad(options_.sector_deg)),
      histogram_(sectors_, 0.0),
      blocked_(sectors_, false),
      binary_(sectors_, false) {}

double VectorFieldHistogram::sector_center(std::size_t k) const {
  return -std::numbers::pi + (static_cast<double>(k) + 0.5) * sector_rad_;
}

std::size_t VectorFieldHistogram::sector_of(double angle_rad) const {
  const double a = normalize_angle(angle_rad) + std::numbers::pi;  // (0, 2π]
  return static_cast<std::size_t>(std::floor(a / sector_rad_)) % sectors_;
}

namespace {

double angle_difference(double a, double b) { return std::abs(normalize_angle(a - b)); }

}  // namespace

void VectorFieldHistogram::mark_unseen(const LaserScan& scan) {
  // A sector is seen when its centre direction lies within the scan's field of view.
  for (std::size_t k = 0; k < sectors_; ++k) {
    const double in_laser = normalize_angle(sector_center(k) - scan.laser_offset.theta());
    if (in_laser < scan.angle_min_rad || in_laser > scan.angle_max_rad()) blocked_[k] = true;
  }
}

void VectorFieldHistogram::build_vfh(const std::vector<Eigen::Vector2d>& hits,
                                     const LaserScan& scan) {
  std::vector<double> density(sectors_, 0.0);
  const double weight = std::abs(scan.angle_increment_rad) / sector_rad_;
  for (const auto& p : hits) {
    const double d = p.norm();
    if (d >= options_.window_radius_m) continue;
    density[sector_of(std::atan2(p.y(), p.x()))] += weight * (1.0 - d / options_.window_radius_m);
  }
  // Borenstein & Koren eq. 5: h'_k = Σ_{i=-l..l} (l + 1 − |i|) h_{k+i} / (2l + 1).
  const int l = options_.smoothing_sectors;
  const auto n = static_cast<int>(sectors_);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    for (int i = -l; i <= l; ++i) {
      sum += (l + 1 - std::abs(i)) * density[static_cast<std::size_t>(((k + i) % n + n) % n)];
    }
    histogram_[static_cast<std::size_t>(k)] = sum / (2 * l + 1);
    blocked_[static_cast<std::size_t>(k)] =
        histogram_[static_cast<std::size_t>(k)] > options_.threshold;
  }
}

void VectorFieldHistogram::build_vfh_plus(const std::vector<Eigen::Vector2d>& hits,
                                          double speed_mps) {
  std::fill(histogram_.begin(), histogram_.end(), 0.0);
  const double enlarged = options_.robot_radius_m + options_.safety_distance_m;
  const double d_max = options_.window_radius_m;
  for (const auto& p : hits) {
    const double d = p.norm();
    if (d >= d_max) continue;
    const double magnitude = 1.0 - (d / d_max) * (d / d_max);
    const double beta = std::atan2(p.y(), p.x());
    const double gamma = d > enlarged ? std::asin(enlarged / d) : std::numbers::pi / 2.0;
    // Every sector whose centre lies within ±γ of the hit's direction.
    const auto span = static_cast<int>(std::ceil(gamma / sector_rad_)) + 1;
    const auto centre = static_cast<int>(sector_of(beta));
    const auto n = static_cast<int>(sectors_);
    for (int i = -span; i <= span; ++i) {
      const auto k = static_cast<std::size_t>(((centre + i) % n + n) % n);
      if (angle_difference(sector_center(k), beta) <= gamma) {
        histogram_[k] = std::max(histogram_[k], magnitude);
      }
    }
  }
  // Binary histogram with hysteresis (Ulrich & Borenstein eq. 7).
  for (std::size_t k = 0; k < sectors_; ++k) {
    if (histogram_[k] > options_.threshold_high) binary_[k] = true;
    if (histogram_[k] < options_.threshold_low) binary_[k] = false;
    blocked_[k] = binary_[k];
  }
  if (!options_.masked) return;
  // Masked polar histogram: at speed v the chair turns on circles of radius r = v / ω_max; a
  // hit within r + r_rs of the right (left) circle's centre blocks every direction beyond it on
  // that side.
  const double radius = std::abs(speed_mps) / options_.max_turn_rate_radps;
  double right_limit = -std::numbers::pi;
  double left_limit = std::numbers::pi;
  for (const auto& p : hits) {
    if (p.norm() >= d_max) continue;
    const double beta = std::atan2(p.y(), p.x());
    if (beta < 0.0 && (p - Eigen::Vector2d(0.0, -radius)).norm() < radius + enlarged) {
      right_limit = std::max(right_limit, beta);
    }
    if (beta > 0.0 && (p - Eigen::Vector2d(0.0, radius)).norm() < radius + enlarged) {
      left_limit = std::min(left_limit, beta);
    }
  }
  for (std::size_t k = 0; k < sectors_; ++k) {
    const double a = sector_center(k);
    if (a < right_limit || a > left_limit) blocked_[k] = true;
  }
}

namespace {

// A valley: a maximal run of free sectors, [start, start + size) modulo n.
struct Valley {
  int start;
  int size;
};

// The valleys of the polar histogram, starting after its first blocked sector (-1: none).
std::vector<Valley> free_valleys(const std::vector<bool>& blocked, int first_blocked) {
  const auto n = static_cast<int>(blocked.size());
  std::vector<Valley> valleys;
  for (int i = 1; i <= n; ++i) {
    const int k = (first_blocked + i) % n;
    if (blocked[static_cast<std::size_t>(k)]) continue;
    if (!valleys.empty() && (valleys.back().start + valleys.back().size) % n == k) {
      ++valleys.back().size;
    } else {
      valleys.push_back({k, 1});
    }
  }
  return valleys;
}

// Where VFH steers in valley v for target sector t (Borenstein & Koren 1991): a narrow valley's
// middle; in a wide one the target itself (kept s_max/2 from the borders) or, when the target is
// outside, s_max/2 into the valley from its border nearest the target. Also the sectors from
// the target to the valley (0 inside).
struct ValleyChoice {
  double position;
  int to_valley;
};

ValleyChoice steer_in(const Valley& v, int t, int n, int s_max) {
  const auto distance = [n](int a, int b) {
    const int d = std::abs(a - b) % n;
    return std::min(d, n - d);
  };
  const int last = v.start + v.size - 1;  // may exceed n: positions are unwrapped
  int inside = -1;                        // the target's position inside the valley, if it is in it
  for (int i = 0; i < v.size; ++i) {
    if ((v.start + i) % n == t) inside = v.start + i;
  }
  const double middle = v.start + (v.size - 1) / 2.0;
  if (inside >= 0) {
    if (v.size <= s_max) return {middle, 0};
    return {std::clamp(static_cast<double>(inside), v.start + s_max / 2.0, last - s_max / 2.0), 0};
  }
  const int near_start = distance(v.start % n, t);
  const int near_end = distance(last % n, t);
  const int to_valley = std::min(near_start, near_end);
  if (v.size <= s_max) return {middle, to_valley};
  // k_n + s_max/2: into the valley from its near border.
  return {near_start <= near_end ? v.start + s_max / 2.0 : last - s_max / 2.0, to_valley};
}

}  // namespace

std::optional<double> VectorFieldHistogram::select_vfh(std::size_t target) const {
  const auto n = static_cast<int>(sectors_);
  int first_blocked = -1;
  for (int k = 0; k < n; ++k) {
    if (blocked_[static_cast<std::size_t>(k)]) {
      first_blocked = k;
      break;
    }
  }
  if (first_blocked < 0) return sector_center(target);  // nothing in the way
  const std::vector<Valley> valleys = free_valleys(blocked_, first_blocked);
  if (valleys.empty()) return std::nullopt;
  double best_position = 0.0;
  int best_distance = n + 1;
  for (const Valley& v : valleys) {
    const ValleyChoice choice =
        steer_in(v, static_cast<int>(target), n, options_.wide_valley_sectors);
    if (choice.to_valley < best_distance) {
      best_distance = choice.to_valley;
      best_position = choice.position;
    }
  }
  return -std::numbers::pi + (best_position + 0.5) * sector_rad_;
}

std::optional<double> VectorFieldHistogram::select_vfh_plus(std::size_t target,
                                                            double target_direction) const {
  const auto n = static_cast<int>(sectors_);
  const int s_max = options_.wide_valley_sectors;
  std::vector<double> candidates;
  int first_blocked = -1;
  for (int k = 0; k < n; ++k) {
    if (blocked_[static_cast<std::size_t>(k)]) {
      first_blocked = k;
      break;
    }
  }
  if (first_blocked < 0) {
    candidates.push_back(target_direction);
  } else {
    int run_start = -1;
    for (int i = 1; i <= n + 1; ++i) {
      const int k = (first_blocked + i) % n;
      const bool free = !blocked_[static_cast<std::size_t>(k)] && i <= n;
      if (free && run_start < 0) run_start = first_blocked + i;
      if (!free && run_start >= 0) {
        const int run_end = first_blocked + i - 1;  // inclusive, unwrapped
        const int size = run_end - run_start + 1;
        const auto angle_at = [&](double position) {
          return normalize_angle(-std::numbers::pi + (position + 0.5) * sector_rad_);
        };
        if (size <= s_max) {
          candidates.push_back(angle_at(run_start + (size - 1) / 2.0));
        } else {
          candidates.push_back(angle_at(run_start + s_max / 2.0));
          candidates.push_back(angle_at(run_end - s_max / 2.0));
          for (int j = run_start + s_max / 2; j <= run_end - s_max / 2; ++j) {
            if (j % n == static_cast<int>(target)) candidates.push_back(target_direction);
          }
        }
        run_start = -1;
      }
    }
  }
  if (candidates.empty()) return std::nullopt;
  const double previous = previous_direction_.value_or(0.0);
  double best = candidates.front();
  double best_cost = HUGE_VAL;
  for (const double c : candidates) {
    const double cost = options_.target_weight * angle_difference(c, target_direction) +
                        options_.heading_weight * angle_difference(c, 0.0) +
                        options_.previous_weight * angle_difference(c, previous);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  return best;
}

double VectorFieldHistogram::free_distance_m(const std::vector<Eigen::Vector2d>& hits,
                                             double direction_rad) const {
  const Eigen::Vector2d u(std::cos(direction_rad), std::sin(direction_rad));
  double free = HUGE_VAL;
  for (const auto& p : hits) {
    const double along = p.dot(u);
    const double lateral = std::abs(p.x() * u.y() - p.y() * u.x());
    if (along > 0.0 && lateral < options_.robot_radius_m + options_.safety_distance_m) {
      free = std::min(free, along - options_.robot_radius_m);
    }
  }
  return free;
}

SteeringCommand VectorFieldHistogram::steer(const LaserScan& scan, double target_direction_rad,
                                            double speed_mps) {
  std::vector<Eigen::Vector2d> hits;
  hits.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.is_hit(i)) hits.push_back(scan.laser_offset * scan.point(i));
  }
  if (options_.variant == VfhVariant::kVfh) {
    build_vfh(hits, scan);
  } else {
    build_vfh_plus(hits, speed_mps);
  }
  mark_unseen(scan);
  const std::size_t target = sector_of(target_direction_rad);
  const auto direction = options_.variant == VfhVariant::kVfh
                             ? select_vfh(target)
                             : select_vfh_plus(target, target_direction_rad);
  SteeringCommand command;
  if (!direction) {
    // Boxed in: turn on the spot towards the target to look for an opening.
    command.blocked = true;
    command.turn_rate_radps =
        std::copysign(0.5 * options_.max_turn_rate_radps, normalize_angle(target_direction_rad));
    previous_direction_.reset();
    return command;
  }
  command.direction_rad = normalize_angle(*direction);
  previous_direction_ = command.direction_rad;
  command.turn_rate_radps = std::clamp(options_.turn_gain * command.direction_rad,
                                       -options_.max_turn_rate_radps, options_.max_turn_rate_radps);
  if (std::abs(command.direction_rad) > deg_to_rad(options_.turn_in_place_deg)) return command;
  const double density =
      std::min(histogram_[sector_of(command.direction_rad)], options_.speed_density_limit);
  double speed = options_.max_speed_mps * (1.0 - density / options_.speed_density_limit);
  speed *= 1.0 - std::abs(command.turn_rate_radps) / options_.max_turn_rate_radps;
  double nearest = HUGE_VAL;
  const Eigen::Vector2d heading(std::cos(command.direction_rad), std::sin(command.direction_rad));
  for (const auto& p : hits) {
    if (p.dot(heading) > 0.0) nearest = std::min(nearest, p.norm());
  }
  const double clearance = std::max(0.0, nearest - options_.robot_radius_m);
  speed *= std::min(1.0, 0.3 + 0.7 * clearance / options_.slow_down_clearance_m);
  const double free = free_distance_m(hits, command.direction_rad) - options_.stop_margin_m;
  speed = std::min(speed, std::sqrt(2.0 * options_.max_deceleration_mps2 * std::max(0.0, free)));
  command.speed_mps = std::max(0.0, speed);
  return command;
}

}  // namespace laserslam

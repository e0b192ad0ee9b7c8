#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

enum class VfhVariant {
  // Borenstein & Koren 1991: polar obstacle density h_k = Σ m_i over the hits in sector k,
  // m_i = 1 − d_i/d_max, smoothed over ±l sectors (their eq. 5), one threshold, steer into the
  // valley nearest to the target.
  kVfh,
  // Ulrich & Borenstein 1998: every hit enlarged by the robot radius plus a safety distance
  // (γ = asin(r_rs / d)), magnitude 1 − (d/d_max)², binary histogram with two thresholds
  // (hysteresis), masked by the trajectories the robot can turn on at its speed, candidate
  // directions picked by a cost (target, current heading, previous direction).
  kVfhPlus,
};

inline constexpr std::array<std::pair<VfhVariant, std::string_view>, 2> enum_names(VfhVariant) {
  return {{{VfhVariant::kVfh, "vfh"}, {VfhVariant::kVfhPlus, "vfh_plus"}}};
}

struct VfhOptions {
  VfhVariant variant = VfhVariant::kVfhPlus;
  double sector_deg = 5.0;
  double window_radius_m = 3.0;  // d_max: hits further away do not count
  // VFH: smoothing half-width l (sectors) and the density threshold. Each hit weighs its beam's
  // share of a sector, so a wall filling a sector at distance d gives h ≈ 1 − d/d_max.
  int smoothing_sectors = 2;
  double threshold = 0.35;
  // VFH+: hysteresis thresholds on the enlarged magnitude. One hit blocks its enlarged span
  // (the magnitude of a sector is its nearest hit's, 1 − (d/d_max)²): with a laser every hit is
  // a certain obstacle, and summing would let a thin pole through. Blocked when the nearest
  // enlarged hit is closer than d_max·√(1 − high), free again beyond d_max·√(1 − low).
  double threshold_low = 0.4;
  double threshold_high = 0.6;
  double robot_radius_m = 0.45;
  double safety_distance_m = 0.15;
  bool masked = true;
  // Valleys wider than this many sectors are "wide": steer s_max/2 inside their border.
  int wide_valley_sectors = 12;
  // VFH+ cost: μ1 (towards the target), μ2 (current heading), μ3 (previous direction).
  double target_weight = 5.0;
  double heading_weight = 2.0;
  double previous_weight = 2.0;
  // Commands: v = v_max (1 − min(h_c, h_m)/h_m) (1 − |ω|/ω_max), ω = gain · direction.
  double max_speed_mps = 1.0;
  double speed_density_limit = 0.8;  // h_m
  double max_turn_rate_radps = 1.0;
  double turn_gain = 1.5;
  // Beyond this angle between heading and steering direction the chair turns on the spot.
  double turn_in_place_deg = 60.0;
  // The speed also lets the chair stop before the nearest obstacle in its corridor ahead:
  // v ≤ √(2 a (free − stop_margin)).
  double max_deceleration_mps2 = 0.5;
  double stop_margin_m = 0.15;
  // Near obstacles on the way (front half towards the steering direction) the speed falls
  // linearly from full at this clearance to 30 % at none: narrow passages are driven slowly.
  double slow_down_clearance_m = 1.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("variant", variant);
    v("sector_deg", sector_deg);
    v("window_radius_m", window_radius_m);
    v("smoothing_sectors", smoothing_sectors);
    v("threshold", threshold);
    v("threshold_low", threshold_low);
    v("threshold_high", threshold_high);
    v("robot_radius_m", robot_radius_m);
    v("safety_distance_m", safety_distance_m);
    v("masked", masked);
    v("wide_valley_sectors", wide_valley_sectors);
    v("target_weight", target_weight);
    v("heading_weight", heading_weight);
    v("previous_weight", previous_weight);
    v("max_speed_mps", max_speed_mps);
    v("speed_density_limit", speed_density_limit);
    v("max_turn_rate_radps", max_turn_rate_radps);
    v("turn_gain", turn_gain);
    v("turn_in_place_deg", turn_in_place_deg);
    v("max_deceleration_mps2", max_deceleration_mps2);
    v("stop_margin_m", stop_margin_m);
    v("slow_down_clearance_m", slow_down_clearance_m);
  }
  void validate() const;
};

struct SteeringCommand {
  bool blocked = false;        // no free direction: stop and turn towards the target
  double direction_rad = 0.0;  // chosen direction, base frame (0 = straight ahead)
  double speed_mps = 0.0;
  double turn_rate_radps = 0.0;
};

// Obstacle avoidance from one laser scan, in the base frame. Sectors the laser cannot see (the
// back of a 270° scanner) count as blocked: the chair does not drive where it has not looked.
class VectorFieldHistogram {
 public:
  explicit VectorFieldHistogram(VfhOptions options = {});

  // `target_direction_rad`: where the goal (or the next waypoint) lies, base frame.
  SteeringCommand steer(const LaserScan& scan, double target_direction_rad, double speed_mps);

  std::size_t sectors() const { return sectors_; }
  double sector_center(std::size_t k) const;  // base frame, rad
  std::size_t sector_of(double angle_rad) const;
  // The last scan's histogram (VFH: smoothed density; VFH+: enlarged magnitude) and the sectors
  // it counted as blocked (after threshold, hysteresis and mask).
  const std::vector<double>& histogram() const { return histogram_; }
  const std::vector<bool>& blocked() const { return blocked_; }
  const VfhOptions& options() const { return options_; }

 private:
  void build_vfh(const std::vector<Eigen::Vector2d>& hits, const LaserScan& scan);
  void build_vfh_plus(const std::vector<Eigen::Vector2d>& hits, double speed_mps);
  void mark_unseen(const LaserScan& scan);
  double free_distance_m(const std::vector<Eigen::Vector2d>& hits, double direction_rad) const;
  std::optional<double> select_vfh(std::size_t target) const;
  std::optional<double> select_vfh_plus(std::size_t target, double target_direction) const;

  VfhOptions options_;
  std::size_t sectors_;
  double sector_rad_;
  std::vector<double> histogram_;
  std::vector<bool> blocked_;
  std::vector<bool> binary_;  // VFH+ hysteresis state
  std::optional<double> previous_direction_;
};

}  // namespace laserslam

#include "laserslam/pipelines/helmet/headslam_presets.h"

#include "laserslam/common/error.h"

namespace laserslam {

HeadSlamOptions headslam_paper_options() {
  HeadSlamOptions o;
  o.odometry = HeadOdometrySource::kStep;
  o.step.mode = StepOdometryMode::kFixedSpeed;
  o.step.walking_speed_mps = 1.35;
  RbpfOptions& s = o.slam;
  s.particles = 100;
  s.resample_threshold = 0.5;
  // "A new observation every 5 scans or after a rotation above 0.5 rad".
  s.update.every_nth_scan = 5;
  s.update.angular_update_rad = 0.5;
  s.update.linear_update_m = 0.0;
  s.update.temporal_update_s = 0.0;
  // GMapping's defaults: delta 0.05, sigma 0.05, maxUrange = the laser's range, srr 0.1,
  // srt 0.2, str 0.1, stt 0.2; readings without echo carry no information.
  s.grid.resolution_m = 0.05;
  s.range_data.max_usable_range_m = 4.0;
  s.range_data.no_return_clear_distance_m = 0.0;
  s.points.max_range_m = 4.0;
  s.points.min_spacing_m = 0.0;
  s.matcher.sigma_m = 0.05;
  s.matcher.degeneracy_ratio = 0.0;
  s.motion.translation_per_translation = 0.1;
  s.motion.rotation_per_translation_rad_per_m = 0.2;
  s.motion.translation_per_rotation_m_per_rad = 0.1;
  s.motion.rotation_per_rotation = 0.2;
  s.refine_between_updates = false;
  return o;
}

HeadSlamOptions headslam_laserslam_options() {
  HeadSlamOptions o;
  o.odometry = HeadOdometrySource::kStep;
  o.step.mode = StepOdometryMode::kStepLength;
  o.step.weinberg_k = 0.44;
  RbpfOptions& s = o.slam;
  s.particles = 30;
  s.update.linear_update_m = 0.3;
  s.update.angular_update_rad = 0.2;
  s.grid.resolution_m = 0.05;
  // Map with every beam up to the laser's range (no-returns clear free space), but match only
  // points well inside what earlier scans mapped, in observed cells: the map's edge is no wall.
  s.range_data.max_usable_range_m = 4.0;
  s.range_data.no_return_clear_distance_m = 3.5;
  s.points.max_range_m = 3.0;
  s.points.min_spacing_m = 0.0;
  s.match_observed_only = true;
  // The matcher measures distances to each wall cell's learnt surface, a piece about a cell
  // long: along a wall these pieces leave a cell-periodic ripple that the 1 % default takes for
  // information along a corridor. The proposal then snaps to the ripple instead of following
  // the odometry there, most of all with few wall points (the head pitched down, floor hits
  // dropped: 35° look-down, 15 s, max marker error 0.61 m at 1 %, 0.26 m at 5 %).
  s.matcher.degeneracy_ratio = 0.05;
  // The heading comes from the IMU (0.1° noise, < 1°/min drift), not from wheels.
  s.motion.rotation_per_translation_rad_per_m = 0.02;
  s.motion.rotation_per_rotation = 0.05;
  return o;
}

const std::vector<std::string>& headslam_preset_names() {
  static const std::vector<std::string> names = {"paper", "laserslam"};
  return names;
}

HeadSlamOptions headslam_preset(const std::string& name, const std::string& key) {
  if (name == "paper") return headslam_paper_options();
  if (name == "laserslam") return headslam_laserslam_options();
  throw ConfigError(key, "unknown preset '" + name + "' (known: paper, laserslam)");
}

}  // namespace laserslam

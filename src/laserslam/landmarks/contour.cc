#include "laserslam/landmarks/contour.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void ContourOptions::validate() const {
  require_positive(jump_distance_m, "jump_distance_m");
  require_in_range(jump_ratio, 0.0, 1.0, "jump_ratio");
  require_positive(max_range_m, "max_range_m");
}

std::vector<Contour> split_contours(const LaserScan& scan, const ContourOptions& options) {
  std::vector<Contour> contours;
  const auto usable = [&](std::size_t beam) {
    return scan.is_hit(beam) && scan.ranges_m[beam] <= options.max_range_m;
  };
  // Range of the beam before/after a contour end: no return counts as infinitely far.
  const auto range_or_far = [&](std::size_t beam) {
    return usable(beam) ? static_cast<double>(scan.ranges_m[beam]) : HUGE_VAL;
  };
  Contour current;
  std::size_t previous = 0;
  const auto close_contour = [&](std::size_t next_beam, bool has_next) {
    if (current.points.empty()) return;
    const double last_range = scan.ranges_m[current.beams.back()];
    current.front_at_end = !has_next || range_or_far(next_beam) > last_range;
    contours.push_back(std::move(current));
    current = Contour{};
  };
  for (std::size_t beam = 0; beam < scan.size(); ++beam) {
    if (!usable(beam)) {
      close_contour(beam, true);
      continue;
    }
    const Eigen::Vector2d point = scan.point(beam);
    const double range = scan.ranges_m[beam];
    if (!current.points.empty()) {
      const bool adjacent = beam == previous + 1;
      const double gap = (point - current.points.back()).norm();
      const double limit = std::max(options.jump_distance_m, options.jump_ratio * range);
      if (!adjacent || gap > limit) close_contour(beam, true);
    }
    if (current.points.empty()) {
      current.front_at_start = beam == 0 || range_or_far(beam - 1) > range;
    }
    current.points.push_back(point);
    current.beams.push_back(beam);
    previous = beam;
  }
  close_contour(0, false);
  return contours;
}

}  // namespace laserslam

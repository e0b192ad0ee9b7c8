#include "laserslam/landmarks/landmark_extractor.h"

#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void LandmarkExtractorOptions::validate() const {
  require_non_negative(min_corner_separation_m, "min_corner_separation_m");
  validate_nested(contour, "contour");
  validate_nested(css, "css");
  validate_nested(corner, "corner");
  validate_nested(pole, "pole");
}

LandmarkExtractor::LandmarkExtractor(const LandmarkExtractorOptions& options) : options_(options) {
  options_.validate();
}

LandmarkExtraction LandmarkExtractor::extract(const LaserScan& scan) const {
  LandmarkExtraction result;
  LandmarkCounts& local = result.counts;
  std::vector<Landmark>& landmarks = result.landmarks;
  const double min_angle = deg_to_rad(options_.css.min_corner_angle_deg);
  const auto contours = split_contours(scan, options_.contour);
  local.contours = contours.size();
  for (const Contour& contour : contours) {
    if (options_.detect_poles) {
      if (auto pole = detect_pole(contour, options_.pole)) {
        landmarks.push_back(*pole);
        ++local.poles;
        continue;  // a pole's few points hold no corner
      }
    }
    if (!options_.detect_corners) continue;
    const std::size_t first_of_contour = landmarks.size();
    for (const CssCorner& corner : find_css_corners(contour.points, options_.css)) {
      ++local.css_corners;
      auto landmark = refine_corner(contour, corner, min_angle, options_.corner);
      if (!landmark) {
        ++local.rejected_corners;
        continue;
      }
      Landmark* same = nullptr;
      for (std::size_t i = first_of_contour; i < landmarks.size(); ++i) {
        if ((landmarks[i].position_m - landmark->position_m).norm() <
            options_.min_corner_separation_m) {
          same = &landmarks[i];
        }
      }
      if (same == nullptr) {
        landmarks.push_back(*landmark);
        ++local.corners;
      } else {
        if (std::abs(landmark->shape) > std::abs(same->shape)) *same = *landmark;
        ++local.merged_corners;
      }
    }
  }
  return result;
}

}  // namespace laserslam

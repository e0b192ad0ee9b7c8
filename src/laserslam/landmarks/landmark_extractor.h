#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/landmarks/contour.h"
#include "laserslam/landmarks/corner_refinement.h"
#include "laserslam/landmarks/curvature_scale_space.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/landmarks/pole_detector.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

struct LandmarkExtractorOptions {
  bool detect_corners = true;
  bool detect_poles = true;
  // Two corners of one contour closer than this are one corner seen twice (two coarse extrema
  // whose side lines meet at the same point): the sharper is kept.
  double min_corner_separation_m = 0.2;
  ContourOptions contour;
  CurvatureScaleSpaceOptions css;
  CornerRefinementOptions corner;
  PoleDetectorOptions pole;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("detect_corners", detect_corners);
    v("detect_poles", detect_poles);
    v("min_corner_separation_m", min_corner_separation_m);
    v("contour", contour);
    v("css", css);
    v("corner", corner);
    v("pole", pole);
  }
  void validate() const;
};

struct LandmarkCounts {
  std::size_t contours = 0;
  std::size_t css_corners = 0;       // coarse-scale extrema selected and tracked
  std::size_t rejected_corners = 0;  // failed the side-line checks
  std::size_t merged_corners = 0;    // refined onto a corner already found
  std::size_t corners = 0;
  std::size_t poles = 0;
};

struct LandmarkExtraction {
  std::vector<Landmark> landmarks;
  LandmarkCounts counts;
};

// scan → contours → CSS corners (refined) and poles, in the laser frame.
class LandmarkExtractor {
 public:
  explicit LandmarkExtractor(const LandmarkExtractorOptions& options = {});

  LandmarkExtraction extract(const LaserScan& scan) const;
  const LandmarkExtractorOptions& options() const { return options_; }

 private:
  LandmarkExtractorOptions options_;
};

}  // namespace laserslam

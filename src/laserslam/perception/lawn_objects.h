#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/geometry/convex_hull.h"
#include "laserslam/geometry/oriented_rectangle.h"
#include "laserslam/geometry/rectangle_fit.h"
#include "laserslam/perception/layered_grid.h"

namespace laserslam {

struct ObjectExtractionOptions {
  // Cells of one layer closer than this belong to one object: tilted scans cross a low object
  // along a few curves, so its cells come in strips with unseen cells between them.
  double link_distance_m = 0.3;
  // Holes up to this area inside a region belong to it (the unseen top of a flower bed between
  // the tilted scans' curves); larger ones are open ground (a lawn fenced by a hedge).
  double max_hole_area_m2 = 8.0;
  std::size_t min_points = 20;  // smaller regions are noise, not objects
  // Low-object evidence this close to a cell hit at obstacle height belongs to that obstacle:
  // the legs under a table top, the foot of a hedge or a post seen by a tilted scan.
  double obstacle_clearance_m = 0.10;
  // Points within this of an object's top (its 95th height percentile) lie on its top face,
  // inside the outline; the others lie on its vertical faces and trace the outline.
  double top_margin_m = 0.03;
  // Scans tilted at most this much are level scans (their hits trace a tall obstacle's outline).
  double level_tilt_rad = 0.01;
  RectangleFitOptions fit;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("link_distance_m", link_distance_m);
    v("max_hole_area_m2", max_hole_area_m2);
    v("min_points", min_points);
    v("obstacle_clearance_m", obstacle_clearance_m);
    v("top_margin_m", top_margin_m);
    v("level_tilt_rad", level_tilt_rad);
    v("fit_initial_gate_m", fit.initial_gate_m);
    v("fit_min_gate_m", fit.min_gate_m);
    v("fit_min_side_points", fit.min_side_points);
    v("fit_robust_start", fit.robust_start);
    v("fit_start_band_fraction", fit.start_band_fraction);
  }
  void validate() const;
};

// One object of the lawn map: a connected region of the obstacle or low-object layer.
struct LawnObject {
  int id = 0;
  LawnLayer layer = LawnLayer::kObstacle;
  std::size_t cells = 0;           // cells of its layer
  std::vector<Cell> region;        // its region: the cells linked and filled, as drawn
  std::size_t points = 0;          // laser points on it (current pass only)
  std::size_t outline_points = 0;  // of them, on its vertical faces
  double height_m = 0.0;           // its top above the ground
  double last_seen_s = 0.0;
  Polygon2 outline;                      // convex hull of its points on the horizontal plane
  OrientedRectangle min_area_rectangle;  // of the outline (rotating calipers)
  RectangleFit fitted;  // least-squares rectangle on the face points: its dimensions
};

// Objects of the obstacle and low-object layers, largest first within each layer.
std::vector<LawnObject> extract_objects(const LayeredGrid& grid,
                                        const ObjectExtractionOptions& options);

}  // namespace laserslam

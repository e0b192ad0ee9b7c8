#pragma once

#include <Eigen/Core>

#include "laserslam/io/image.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/sim/world.h"

namespace laserslam {

struct WorldRasterOptions {
  double resolution_m = 0.05;
  // Objects that reach into [min_height_m, max_height_m] are obstacles (a planning map for a
  // wheelchair: 0.05 .. 1.3 m; what a level laser at height h sees: h .. h).
  double min_height_m = 0.05;
  double max_height_m = 2.0;
  double margin_m = 1.0;  // free border around the objects

  template <typename Visitor>
  void visit(Visitor& v) {
    v("resolution_m", resolution_m);
    v("min_height_m", min_height_m);
    v("max_height_m", max_height_m);
    v("margin_m", margin_m);
  }
  void validate() const;
};

// The world's footprint as an occupancy image (map_server convention: 0 occupied, 254 free,
// row 0 at the top, origin_m = lower-left corner), for planning and for comparing maps with the
// truth. A cell is occupied when an object's footprint covers its centre or an edge of the
// footprint crosses it, so walls thinner than a cell stay closed.
struct WorldRaster {
  GrayImage image;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();

  bool occupied(int x, int y) const { return image.at(x, y) == 0; }
  // Pixel of a world point (may be outside the image).
  Eigen::Vector2i pixel(const Eigen::Vector2d& point) const;
  Eigen::Vector2d center(int x, int y) const;  // world position of a pixel's centre
  MapYaml map_yaml(const std::string& image_file) const;
};

WorldRaster rasterize_world(const World& world, const WorldRasterOptions& options = {});

}  // namespace laserslam

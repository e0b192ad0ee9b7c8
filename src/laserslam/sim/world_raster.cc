#include "laserslam/sim/world_raster.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"

namespace laserslam {

void WorldRasterOptions::validate() const {
  require_positive(resolution_m, "resolution_m");
  require(max_height_m >= min_height_m, "max_height_m", "must be >= min_height_m");
  require_non_negative(margin_m, "margin_m");
}

Eigen::Vector2i WorldRaster::pixel(const Eigen::Vector2d& point) const {
  const int x = static_cast<int>(std::floor((point.x() - origin_m.x()) / resolution_m));
  const int row_from_bottom =
      static_cast<int>(std::floor((point.y() - origin_m.y()) / resolution_m));
  return {x, image.height - 1 - row_from_bottom};
}

Eigen::Vector2d WorldRaster::center(int x, int y) const {
  return origin_m + resolution_m * Eigen::Vector2d(x + 0.5, image.height - 1 - y + 0.5);
}

MapYaml WorldRaster::map_yaml(const std::string& image_file) const {
  MapYaml yaml;
  yaml.image = image_file;
  yaml.resolution_m = resolution_m;
  yaml.origin_x_m = origin_m.x();
  yaml.origin_y_m = origin_m.y();
  return yaml;
}

WorldRaster rasterize_world(const World& world, const WorldRasterOptions& options) {
  options.validate();
  const auto bounds = world.bounds();
  if (!bounds) throw ConfigError("world", "the world has no objects to rasterise");
  WorldRaster raster;
  raster.resolution_m = options.resolution_m;
  const double r = options.resolution_m;
  raster.origin_m = bounds->min - Eigen::Vector2d::Constant(options.margin_m);
  const Eigen::Vector2d size = bounds->size() + Eigen::Vector2d::Constant(2.0 * options.margin_m);
  const double pixels = std::ceil(size.x() / r) * std::ceil(size.y() / r);
  if (pixels > 4e8) throw ConfigError("resolution_m", "raster would exceed 400 million pixels");
  raster.image = GrayImage(static_cast<int>(std::ceil(size.x() / r)),
                           static_cast<int>(std::ceil(size.y() / r)), 254);
  const auto in_band = [&](double base, double top) {
    return top >= options.min_height_m && base <= options.max_height_m;
  };
  const auto mark = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i px = raster.pixel(p);
    if (raster.image.contains(px.x(), px.y())) raster.image.at(px.x(), px.y()) = 0;
  };
  const auto fill = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const auto& inside) {
    const Eigen::Vector2i a = raster.pixel({lo.x(), hi.y()});
    const Eigen::Vector2i b = raster.pixel({hi.x(), lo.y()});
    for (int y = std::max(0, a.y()); y <= std::min(raster.image.height - 1, b.y()); ++y) {
      for (int x = std::max(0, a.x()); x <= std::min(raster.image.width - 1, b.x()); ++x) {
        if (inside(raster.center(x, y))) raster.image.at(x, y) = 0;
      }
    }
  };
  for (const Prism& prism : world.prisms) {
    if (!in_band(prism.base_m, prism.top_m)) continue;
    Eigen::Vector2d lo = prism.footprint[0];
    Eigen::Vector2d hi = prism.footprint[0];
    for (const auto& p : prism.footprint) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    fill(lo, hi, [&](const Eigen::Vector2d& c) { return point_in_polygon(prism.footprint, c); });
    // Edges: sample at a quarter cell so that thin walls leave no gaps.
    const std::size_t n = prism.footprint.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d a = prism.footprint[k];
      const Eigen::Vector2d b = prism.footprint[(k + 1) % n];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * r))));
      for (int i = 0; i <= steps; ++i) mark(a + (b - a) * (static_cast<double>(i) / steps));
    }
  }
  for (const Cylinder& c : world.cylinders) {
    if (!in_band(c.base_m, c.top_m)) continue;
    const Eigen::Vector2d rr = Eigen::Vector2d::Constant(c.radius_m);
    fill(c.center - rr, c.center + rr,
         [&](const Eigen::Vector2d& p) { return (p - c.center).norm() <= c.radius_m; });
    mark(c.center);
  }
  return raster;
}

}  // namespace laserslam

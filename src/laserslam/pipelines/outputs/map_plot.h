#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/image.h"

namespace laserslam {

// A picture of a run in the map frame: an occupancy grid (or a plain background) with paths,
// landmarks and markers drawn on it, written as PNG. Pixel (0, 0) is the top-left corner.
class MapPlot {
 public:
  // Covers `min_m`..`max_m` at `resolution_m` per pixel, white.
  MapPlot(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double resolution_m);

  // Grey levels of the grid's cells (white free, black occupied, light grey unknown).
  void draw_grid(const OccupancyGrid& grid);
  // A map_server-style image (row 0 at the top) placed with its lower-left corner at origin_m.
  void draw_image(const GrayImage& image, double resolution_m, const Eigen::Vector2d& origin_m,
                  Rgb occupied_color);
  void draw_path(const std::vector<Eigen::Vector2d>& points, Rgb color, int thickness_px = 1);
  void draw_trajectory(const Trajectory& trajectory, Rgb color, int thickness_px = 1);
  void draw_disc(const Eigen::Vector2d& point, double radius_px, Rgb color);
  void draw_cross(const Eigen::Vector2d& point, double half_size_px, Rgb color);
  void draw_ring(const Eigen::Vector2d& point, double radius_px, Rgb color);

  Eigen::Vector2d to_pixel(const Eigen::Vector2d& point_m) const;
  const RgbImage& image() const { return image_; }
  void write(const std::filesystem::path& path) const;

 private:
  Eigen::Vector2d min_m_;
  double resolution_m_;
  RgbImage image_;
};

}  // namespace laserslam

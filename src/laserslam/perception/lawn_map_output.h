#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/io/image.h"
#include "laserslam/perception/lawn_objects.h"

namespace laserslam {

// objects.json: {"resolution_m": r, "objects": [{"id", "layer", "center_m", "length_m",
// "width_m", "orientation_deg", "height_m", "corners_m", "outline_m", ...}]}. See docs/lawn.md.
std::string objects_to_json(const std::vector<LawnObject>& objects, double resolution_m);
// Written atomically (temp file + rename).
void write_objects_json(const std::filesystem::path& path, const std::vector<LawnObject>& objects,
                        double resolution_m);

// The layered map as a picture, one pixel per cell, north up: unknown grey, free/mowable light
// green, low objects orange, obstacles black; each object's fitted rectangle (red for low
// objects, blue for obstacles) and outline (thin); the platform's path and scan stations.
struct LawnMapPicture {
  RgbImage image;
  Cell min_cell;  // cell at the lower-left pixel
  double resolution_m = 0.05;
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& point_m) const;
};
LawnMapPicture render_lawn_map(const LayeredGrid& grid, const std::vector<LawnObject>& objects,
                               const std::vector<Eigen::Vector2d>& stations_m,
                               int margin_cells = 10);

}  // namespace laserslam

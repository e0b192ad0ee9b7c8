#include "laserslam/perception/lawn_map_output.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "laserslam/geometry/angle.h"
#include "laserslam/io/atomic_file.h"

namespace laserslam {
namespace {

nlohmann::json point_json(const Eigen::Vector2d& point) { return {point.x(), point.y()}; }

nlohmann::json rectangle_json(const OrientedRectangle& rectangle) {
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& corner : rectangle.corners()) corners.push_back(point_json(corner));
  return {{"center_m", point_json(rectangle.center_m)},
          {"length_m", rectangle.length_m},
          {"width_m", rectangle.width_m},
          {"orientation_deg", rad_to_deg(rectangle.angle_rad)},
          {"corners_m", corners}};
}

Rgb layer_color(LawnLayer layer) {
  switch (layer) {
    case LawnLayer::kUnknown:
      return {205, 205, 205};
    case LawnLayer::kFree:
      return {214, 240, 200};
    case LawnLayer::kLowObject:
      return {240, 150, 40};
    case LawnLayer::kObstacle:
      return {20, 20, 20};
  }
  return {255, 0, 255};
}

}  // namespace

std::string objects_to_json(const std::vector<LawnObject>& objects, double resolution_m) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& object : objects) {
    const OrientedRectangle& fitted = object.fitted.rectangle;
    nlohmann::json outline = nlohmann::json::array();
    for (const auto& vertex : object.outline) outline.push_back(point_json(vertex));
    nlohmann::json entry = rectangle_json(fitted);
    entry["id"] = object.id;
    entry["layer"] = lawn_layer_name(object.layer);
    entry["height_m"] = object.height_m;
    entry["area_m2"] = fitted.area_m2();
    entry["cells"] = object.cells;
    entry["points"] = object.points;
    entry["outline_points"] = object.outline_points;
    entry["last_seen_s"] = object.last_seen_s;
    entry["length_fitted"] = object.fitted.length_fitted;
    entry["width_fitted"] = object.fitted.width_fitted;
    entry["side_points"] = object.fitted.side_points;
    entry["fit_rms_m"] = object.fitted.rms_residual_m;
    entry["min_area_rectangle"] = rectangle_json(object.min_area_rectangle);
    entry["outline_m"] = outline;
    list.push_back(entry);
  }
  const nlohmann::json document = {{"resolution_m", resolution_m}, {"objects", list}};
  return document.dump(2) + "\n";
}

void write_objects_json(const std::filesystem::path& path, const std::vector<LawnObject>& objects,
                        double resolution_m) {
  write_file_atomically(path, objects_to_json(objects, resolution_m));
}

Eigen::Vector2d LawnMapPicture::to_pixel(const Eigen::Vector2d& point_m) const {
  const Eigen::Vector2d local = point_m / resolution_m - Eigen::Vector2d(min_cell.x, min_cell.y);
  return {local.x(), image.height - local.y()};
}

LawnMapPicture render_lawn_map(const LayeredGrid& grid, const std::vector<LawnObject>& objects,
                               const std::vector<Eigen::Vector2d>& stations_m, int margin_cells) {
  LawnMapPicture picture;
  picture.resolution_m = grid.resolution_m();
  const auto bounds = grid.bounds();
  if (!bounds) {
    picture.image = RgbImage(1, 1, layer_color(LawnLayer::kUnknown));
    return picture;
  }
  picture.min_cell = {bounds->first.x - margin_cells, bounds->first.y - margin_cells};
  const int width = bounds->second.x - bounds->first.x + 1 + 2 * margin_cells;
  const int height = bounds->second.y - bounds->first.y + 1 + 2 * margin_cells;
  picture.image = RgbImage(width, height, layer_color(LawnLayer::kUnknown));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Cell cell{picture.min_cell.x + x, picture.min_cell.y + (height - 1 - y)};
      picture.image.set(x, y, layer_color(grid.layer(cell)));
    }
  }
  const auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb color,
                        int width_px) {
    const Eigen::Vector2d pa = picture.to_pixel(a);
    const Eigen::Vector2d pb = picture.to_pixel(b);
    picture.image.draw_line(pa.x(), pa.y(), pb.x(), pb.y(), color, width_px);
  };
  for (std::size_t i = 1; i < stations_m.size(); ++i) {
    line(stations_m[i - 1], stations_m[i], {90, 90, 230}, 1);
  }
  for (const auto& station : stations_m) {
    const Eigen::Vector2d p = picture.to_pixel(station);
    picture.image.draw_disc(p.x(), p.y(), 2.5, {40, 40, 200});
  }
  for (const auto& object : objects) {
    // The region as the object claims it, over what the cells alone say (a bed's unseen top).
    for (const Cell& cell : object.region) {
      const int x = cell.x - picture.min_cell.x;
      const int y = height - 1 - (cell.y - picture.min_cell.y);
      if (grid.layer(cell) != LawnLayer::kObstacle)
        picture.image.set(x, y, layer_color(object.layer));
    }
  }
  for (const auto& object : objects) {
    const Rgb color = object.layer == LawnLayer::kLowObject ? Rgb{220, 30, 30} : Rgb{30, 110, 230};
    for (std::size_t i = 0; i < object.outline.size(); ++i) {
      line(object.outline[i], object.outline[(i + 1) % object.outline.size()], {120, 60, 160}, 1);
    }
    const auto corners = object.fitted.rectangle.corners();
    for (std::size_t i = 0; i < corners.size(); ++i) {
      line(corners[i], corners[(i + 1) % corners.size()], color, 2);
    }
  }
  return picture;
}

}  // namespace laserslam

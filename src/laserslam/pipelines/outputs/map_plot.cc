#include "laserslam/pipelines/outputs/map_plot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/io/image_file.h"

namespace laserslam {

MapPlot::MapPlot(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double resolution_m)
    : min_m_(min_m), resolution_m_(resolution_m) {
  const Eigen::Vector2d size = (max_m - min_m) / resolution_m;
  // Bounded so that a runaway extent cannot ask for gigabytes.
  const int width = std::clamp(static_cast<int>(std::ceil(size.x())), 1, 8000);
  const int height = std::clamp(static_cast<int>(std::ceil(size.y())), 1, 8000);
  image_ = RgbImage(width, height, {255, 255, 255});
}

Eigen::Vector2d MapPlot::to_pixel(const Eigen::Vector2d& point_m) const {
  const Eigen::Vector2d p = (point_m - min_m_) / resolution_m_;
  return {p.x(), image_.height - p.y()};
}

void MapPlot::draw_grid(const OccupancyGrid& grid) {
  for (int y = 0; y < image_.height; ++y) {
    for (int x = 0; x < image_.width; ++x) {
      const Eigen::Vector2d point =
          min_m_ +
          Eigen::Vector2d((x + 0.5) * resolution_m_, (image_.height - y - 0.5) * resolution_m_);
      const Cell cell = grid.cell_of(point);
      if (!grid.is_known(cell)) {
        image_.set(x, y, {225, 225, 225});
        continue;
      }
      const auto level =
          static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - grid.probability(cell))));
      image_.set(x, y, {level, level, level});
    }
  }
}

void MapPlot::draw_image(const GrayImage& background, double resolution_m,
                         const Eigen::Vector2d& origin_m, Rgb occupied_color) {
  for (int y = 0; y < image_.height; ++y) {
    for (int x = 0; x < image_.width; ++x) {
      const Eigen::Vector2d point =
          min_m_ +
          Eigen::Vector2d((x + 0.5) * resolution_m_, (image_.height - y - 0.5) * resolution_m_);
      const auto px = static_cast<int>(std::floor((point.x() - origin_m.x()) / resolution_m));
      const auto py = background.height - 1 -
                      static_cast<int>(std::floor((point.y() - origin_m.y()) / resolution_m));
      if (background.contains(px, py) && background.at(px, py) < 128)
        image_.set(x, y, occupied_color);
    }
  }
}

void MapPlot::draw_path(const std::vector<Eigen::Vector2d>& points, Rgb color, int thickness_px) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d a = to_pixel(points[i - 1]);
    const Eigen::Vector2d b = to_pixel(points[i]);
    image_.draw_line(a.x(), a.y(), b.x(), b.y(), color, thickness_px);
  }
}

void MapPlot::draw_trajectory(const Trajectory& trajectory, Rgb color, int thickness_px) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(trajectory.size());
  for (const auto& pose : trajectory) points.push_back(pose.pose.translation());
  draw_path(points, color, thickness_px);
}

void MapPlot::draw_disc(const Eigen::Vector2d& point, double radius_px, Rgb color) {
  const Eigen::Vector2d p = to_pixel(point);
  image_.draw_disc(p.x(), p.y(), radius_px, color);
}

void MapPlot::draw_cross(const Eigen::Vector2d& point, double half_size_px, Rgb color) {
  const Eigen::Vector2d p = to_pixel(point);
  image_.draw_line(p.x() - half_size_px, p.y() - half_size_px, p.x() + half_size_px,
                   p.y() + half_size_px, color, 1);
  image_.draw_line(p.x() - half_size_px, p.y() + half_size_px, p.x() + half_size_px,
                   p.y() - half_size_px, color, 1);
}

void MapPlot::draw_ring(const Eigen::Vector2d& point, double radius_px, Rgb color) {
  const Eigen::Vector2d p = to_pixel(point);
  const int steps = std::max(12, static_cast<int>(radius_px * 8));
  for (int i = 0; i < steps; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / steps;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / steps;
    image_.draw_line(p.x() + radius_px * std::cos(a0), p.y() + radius_px * std::sin(a0),
                     p.x() + radius_px * std::cos(a1), p.y() + radius_px * std::sin(a1), color, 1);
  }
}

void MapPlot::write(const std::filesystem::path& path) const { write_png(path, image_); }

}  // namespace laserslam

#include "laserslam/io/image.h"

#include <cmath>
#include <cstdlib>

namespace laserslam {

GrayImage::GrayImage(int width_px, int height_px, std::uint8_t fill)
    : width(width_px),
      height(height_px),
      pixels(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px), fill) {}

RgbImage::RgbImage(int width_px, int height_px, Rgb fill)
    : width(width_px),
      height(height_px),
      pixels(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3) {
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill[0];
    pixels[i + 1] = fill[1];
    pixels[i + 2] = fill[2];
  }
}

RgbImage RgbImage::from_gray(const GrayImage& gray) {
  RgbImage image(gray.width, gray.height);
  for (std::size_t i = 0; i < gray.pixels.size(); ++i) {
    image.pixels[3 * i] = image.pixels[3 * i + 1] = image.pixels[3 * i + 2] = gray.pixels[i];
  }
  return image;
}

void RgbImage::set(int x, int y, Rgb color) {
  if (!contains(x, y)) return;
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  pixels[i] = color[0];
  pixels[i + 1] = color[1];
  pixels[i + 2] = color[2];
}

Rgb RgbImage::get(int x, int y) const {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  return {pixels[i], pixels[i + 1], pixels[i + 2]};
}

void RgbImage::draw_disc(double cx, double cy, double radius_px, Rgb color) {
  const int r = static_cast<int>(std::ceil(radius_px));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= radius_px * radius_px + 0.25) {
        set(static_cast<int>(std::lround(cx)) + dx, static_cast<int>(std::lround(cy)) + dy, color);
      }
    }
  }
}

void RgbImage::draw_line(double x0, double y0, double x1, double y1, Rgb color, int thickness) {
  int ax = static_cast<int>(std::lround(x0));
  int ay = static_cast<int>(std::lround(y0));
  const int bx = static_cast<int>(std::lround(x1));
  const int by = static_cast<int>(std::lround(y1));
  const int dx = std::abs(bx - ax);
  const int dy = -std::abs(by - ay);
  const int sx = ax < bx ? 1 : -1;
  const int sy = ay < by ? 1 : -1;
  int error = dx + dy;
  const double radius = 0.5 * (thickness - 1);
  while (true) {
    if (thickness <= 1) {
      set(ax, ay, color);
    } else {
      draw_disc(ax, ay, radius, color);
    }
    if (ax == bx && ay == by) break;
    const int twice = 2 * error;
    if (twice >= dy) {
      error += dy;
      ax += sx;
    }
    if (twice <= dx) {
      error += dx;
      ay += sy;
    }
  }
}

}  // namespace laserslam

#include "laserslam/io/chart.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace laserslam {
namespace {

struct Glyph {
  char character;
  std::array<std::uint8_t, 7> rows;  // bit 4 is the leftmost pixel
};

// The classic 5×7 dot-matrix shapes.
constexpr Glyph kGlyphs[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
    {'<', {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}},
    {'>', {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},
    {'[', {0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}},
    {']', {0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}},
    {'#', {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},
    {'*', {0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00}},
    {'\'', {0x0C, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00}},
    {'|', {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},
    {'!', {0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}},
};

const Glyph* glyph_of(char c) {
  const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& glyph : kGlyphs) {
    if (glyph.character == upper) return &glyph;
  }
  return nullptr;
}

constexpr Rgb kAxis{40, 40, 40};
constexpr Rgb kGrid{225, 225, 225};
constexpr int kLeft = 70;
constexpr int kRight = 20;
constexpr int kTop = 40;
constexpr int kBottom = 60;

std::string tick_label(double value, double step) {
  char text[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(text, sizeof(text), "%.*f", std::min(decimals, 6), value);
  return text;
}

struct Frame {
  int left;
  int top;
  int right;
  int bottom;
  double x_min;
  double x_max;
  double y_min;
  double y_max;
  double px(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double py(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }
};

// Title, axis labels, y grid and ticks; returns the y range used (rounded to ticks).
void draw_axes(RgbImage& image, Frame& frame, const ChartOptions& options) {
  const double step = nice_tick_step(frame.y_max - frame.y_min, 6);
  frame.y_max = std::ceil(frame.y_max / step - 1e-9) * step;
  // An integer tick counter: adding a float step would accumulate rounding error.
  const auto ticks = static_cast<int>(std::floor((frame.y_max - frame.y_min) / step + 0.5));
  for (int tick = 0; tick <= ticks; ++tick) {
    const double y = frame.y_min + tick * step;
    const double py = frame.py(y);
    image.draw_line(frame.left, py, frame.right, py, kGrid);
    const std::string label = tick_label(y, step);
    draw_text(image, frame.left - 6 - text_width_px(label), static_cast<int>(py) - 3, label, kAxis);
  }
  image.draw_line(frame.left, frame.top, frame.left, frame.bottom, kAxis);
  image.draw_line(frame.left, frame.bottom, frame.right, frame.bottom, kAxis);
  draw_text(image, (image.width - text_width_px(options.title, 2)) / 2, 10, options.title, kAxis,
            2);
  draw_text(image, (frame.left + frame.right - text_width_px(options.x_label)) / 2,
            image.height - 14, options.x_label, kAxis);
  draw_text(image, 4, frame.top - 14, options.y_label, kAxis);
}

void draw_legend(RgbImage& image, const Frame& frame, const std::vector<ChartSeries>& series) {
  int y = frame.top + 4;
  for (const ChartSeries& s : series) {
    if (s.label.empty()) continue;
    const int x = frame.right - 12 - text_width_px(s.label);
    for (int dy = 0; dy < 7; ++dy) image.draw_line(x - 14, y + dy, x - 4, y + dy, s.color);
    draw_text(image, x, y, s.label, kAxis);
    y += 12;
  }
}

double finite_max(const std::vector<ChartSeries>& series, bool x_axis) {
  double best = -INFINITY;
  for (const ChartSeries& s : series) {
    for (const double v : x_axis ? s.x : s.y) {
      if (std::isfinite(v)) best = std::max(best, v);
    }
  }
  return best;
}

double finite_min(const std::vector<ChartSeries>& series, bool x_axis) {
  double best = INFINITY;
  for (const ChartSeries& s : series) {
    for (const double v : x_axis ? s.x : s.y) {
      if (std::isfinite(v)) best = std::min(best, v);
    }
  }
  return best;
}

}  // namespace

int text_width_px(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * 6 * scale;
}

void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb color, int scale) {
  for (const char c : text) {
    const Glyph* glyph = c == ' ' ? nullptr : glyph_of(c);
    if (c != ' ' && glyph == nullptr) glyph = glyph_of('?');
    if (glyph != nullptr) {
      for (int row = 0; row < 7; ++row) {
        for (int column = 0; column < 5; ++column) {
          if ((glyph->rows[static_cast<std::size_t>(row)] & (0x10U >> column)) == 0) continue;
          for (int sy = 0; sy < scale; ++sy) {
            for (int sx = 0; sx < scale; ++sx) {
              image.set(x + column * scale + sx, y + row * scale + sy, color);
            }
          }
        }
      }
    }
    x += 6 * scale;
  }
}

double nice_tick_step(double range, int target_ticks) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(target_ticks, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * power >= raw * (1.0 - 1e-9)) return factor * power;
  }
  return 10.0 * power;
}

RgbImage bar_chart(const std::vector<std::string>& categories,
                   const std::vector<ChartSeries>& series, const ChartOptions& options) {
  RgbImage image(options.width_px, options.height_px);
  double y_max = std::max(finite_max(series, false), options.min_y_max);
  if (!(y_max > 0.0)) y_max = 1.0;
  Frame frame{kLeft, kTop, image.width - kRight, image.height - kBottom, 0.0, 1.0, 0.0, y_max};
  draw_axes(image, frame, options);
  const double group = static_cast<double>(frame.right - frame.left) /
                       static_cast<double>(std::max<std::size_t>(categories.size(), 1));
  const double bar = 0.8 * group / static_cast<double>(std::max<std::size_t>(series.size(), 1));
  // Category labels: every one when they fit, else every k-th.
  int label_every = 1;
  int widest = 0;
  for (const auto& c : categories) widest = std::max(widest, text_width_px(c));
  while (widest + 6 > label_every * group && label_every < 1000) ++label_every;
  for (std::size_t c = 0; c < categories.size(); ++c) {
    const double start = frame.left + group * static_cast<double>(c) + 0.1 * group;
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (c >= series[s].y.size() || !std::isfinite(series[s].y[c])) continue;
      const double value = std::clamp(series[s].y[c], 0.0, frame.y_max);
      const int x0 = static_cast<int>(start + bar * static_cast<double>(s));
      const int x1 = std::max(x0, static_cast<int>(start + bar * static_cast<double>(s + 1)) - 1);
      const int top = static_cast<int>(std::lround(frame.py(value)));
      for (int x = x0; x <= x1; ++x) image.draw_line(x, top, x, frame.bottom - 1, series[s].color);
    }
    if (static_cast<int>(c) % label_every == 0) {
      const int width = text_width_px(categories[c]);
      draw_text(image, static_cast<int>(start + 0.4 * group) - width / 2, frame.bottom + 6,
                categories[c], kAxis);
    }
  }
  draw_legend(image, frame, series);
  return image;
}

RgbImage line_chart(const std::vector<ChartSeries>& series, const ChartOptions& options) {
  RgbImage image(options.width_px, options.height_px);
  double x_min = finite_min(series, true);
  double x_max = finite_max(series, true);
  if (!std::isfinite(x_min)) x_min = 0.0;
  if (!(x_max > x_min)) x_max = x_min + 1.0;
  double y_max = std::max(finite_max(series, false), options.min_y_max);
  if (!(y_max > 0.0)) y_max = 1.0;
  Frame frame{kLeft, kTop, image.width - kRight, image.height - kBottom, x_min, x_max, 0.0, y_max};
  draw_axes(image, frame, options);
  const double x_step = nice_tick_step(x_max - x_min, 8);
  const double first_x = std::ceil(x_min / x_step) * x_step;
  const auto x_ticks = static_cast<int>(std::floor((x_max + 1e-9 - first_x) / x_step));
  for (int tick = 0; tick <= x_ticks; ++tick) {
    const double x = first_x + tick * x_step;
    const double px = frame.px(x);
    image.draw_line(px, frame.bottom, px, frame.bottom + 4, kAxis);
    const std::string label = tick_label(x, x_step);
    draw_text(image, static_cast<int>(px) - text_width_px(label) / 2, frame.bottom + 8, label,
              kAxis);
  }
  for (const ChartSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.y[i + 1])) continue;
      image.draw_line(frame.px(s.x[i]), frame.py(std::min(s.y[i], frame.y_max)),
                      frame.px(s.x[i + 1]), frame.py(std::min(s.y[i + 1], frame.y_max)), s.color,
                      2);
    }
    if (n == 1 && std::isfinite(s.y[0])) {
      image.draw_disc(frame.px(s.x[0]), frame.py(std::min(s.y[0], frame.y_max)), 3, s.color);
    }
  }
  draw_legend(image, frame, series);
  return image;
}

}  // namespace laserslam

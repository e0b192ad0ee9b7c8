#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/image.h"

namespace laserslam {

// Text in a 5×7 pixel bitmap font (digits, letters shown upper-case, common punctuation), each
// glyph `scale` pixels per font pixel, 6·scale wide with spacing. (x, y) is the top-left corner.
void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb color, int scale = 1);
int text_width_px(std::string_view text, int scale = 1);

struct ChartSeries {
  std::string label;
  Rgb color{200, 40, 40};
  std::vector<double> x;  // line charts only
  std::vector<double> y;  // one value per category (bar charts) or per x (line charts)
};

struct ChartOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width_px = 800;
  int height_px = 420;
  // Lowest top of the y axis (so that small errors are not blown up to fill the plot); 0: none.
  double min_y_max = 0.0;
};

// Grouped bars: one group per category, one bar per series; value axis from 0. Non-finite
// values are left out.
RgbImage bar_chart(const std::vector<std::string>& categories,
                   const std::vector<ChartSeries>& series, const ChartOptions& options);

// Poly-lines of (x, y) per series over a shared axis range.
RgbImage line_chart(const std::vector<ChartSeries>& series, const ChartOptions& options);

// 1, 2 or 5 times a power of ten just above `range / target_ticks`, for round axis ticks.
double nice_tick_step(double range, int target_ticks);

}  // namespace laserslam

#include "laserslam/navigation/distance_transform.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace laserslam {
namespace {

constexpr double kFar = 1e20;

// 1D squared distance transform: d(p) = min_q (p − q)² + f(q), as the lower envelope of the
// parabolas rooted at each q (v: their roots, z: where each takes over). Result back in f.
void transform_1d(std::vector<double>& f, std::vector<double>& d, std::vector<std::size_t>& v,
                  std::vector<double>& z, std::size_t n) {
  const auto intersection = [&](std::size_t q, std::size_t r) {
    const auto qd = static_cast<double>(q);
    const auto rd = static_cast<double>(r);
    return ((f[q] + qd * qd) - (f[r] + rd * rd)) / (2.0 * (qd - rd));
  };
  std::size_t k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (std::size_t q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // z[0] = −inf ends the loop at k = 0
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double offset = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = offset * offset + f[v[k]];
  }
  std::copy(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(n), f.begin());
}

}  // namespace

std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& blocked, int width,
                                              int height) {
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  std::vector<double> grid(w * h);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = blocked[i] != 0 ? 0.0 : kFar;
  const std::size_t longest = std::max(w, h);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<std::size_t> v(longest);
  for (std::size_t x = 0; x < w; ++x) {  // columns first, then rows
    for (std::size_t y = 0; y < h; ++y) f[y] = grid[y * w + x];
    transform_1d(f, d, v, z, h);
    for (std::size_t y = 0; y < h; ++y) grid[y * w + x] = f[y];
  }
  std::vector<float> result(w * h);
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) f[x] = grid[y * w + x];
    transform_1d(f, d, v, z, w);
    for (std::size_t x = 0; x < w; ++x) result[y * w + x] = static_cast<float>(f[x]);
  }
  return result;
}

}  // namespace laserslam

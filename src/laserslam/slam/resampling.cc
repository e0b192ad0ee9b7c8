#include "laserslam/slam/resampling.h"

namespace laserslam {

double effective_sample_size(const std::vector<double>& weights) {
  double sum_squares = 0.0;
  for (const double weight : weights) sum_squares += weight * weight;
  return sum_squares > 0.0 ? 1.0 / sum_squares : 0.0;
}

std::vector<std::size_t> low_variance_resample(const std::vector<double>& weights, Rng& rng) {
  const std::size_t n = weights.size();
  std::vector<std::size_t> indices;
  if (n == 0) return indices;
  indices.reserve(n);
  const double step = 1.0 / static_cast<double>(n);
  const double start = uniform01(rng) * step;
  std::size_t index = 0;
  double cumulative = weights[0];
  for (std::size_t m = 0; m < n; ++m) {
    const double u = start + static_cast<double>(m) * step;
    while (u > cumulative && index + 1 < n) cumulative += weights[++index];
    indices.push_back(index);
  }
  return indices;
}

}  // namespace laserslam

#include "laserslam/eval/error_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace laserslam {

ErrorStatistics compute_statistics(std::vector<double> values) {
  ErrorStatistics statistics;
  statistics.count = values.size();
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    statistics.mean = statistics.standard_deviation = statistics.rmse = nan;
    statistics.median = statistics.min = statistics.max = nan;
    return statistics;
  }
  const auto n = static_cast<double>(values.size());
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (const double value : values) {
    sum += value;
    sum_of_squares += value * value;
  }
  statistics.mean = sum / n;
  statistics.rmse = std::sqrt(sum_of_squares / n);
  // Two passes for the deviation: the one-pass formula loses digits when the spread is small
  // against the mean.
  double squared_deviations = 0.0;
  for (const double value : values) {
    squared_deviations += (value - statistics.mean) * (value - statistics.mean);
  }
  statistics.standard_deviation =
      values.size() > 1 ? std::sqrt(squared_deviations / (n - 1.0)) : 0.0;
  std::sort(values.begin(), values.end());
  statistics.min = values.front();
  statistics.max = values.back();
  const std::size_t middle = values.size() / 2;
  statistics.median =
      values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
  return statistics;
}

}  // namespace laserslam

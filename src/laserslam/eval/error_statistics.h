#pragma once

#include <cstddef>
#include <vector>

namespace laserslam {

// Summary of a set of non-negative errors. Figures that need data are NaN when there is none
// (metrics.json writes them as null).
struct ErrorStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  // Sample standard deviation (divides by count - 1, as the benchmark tables and Cartographer's
  // compute_relations_metrics do); 0 for a single value.
  double standard_deviation = 0.0;
  double rmse = 0.0;
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
};

ErrorStatistics compute_statistics(std::vector<double> values);

}  // namespace laserslam

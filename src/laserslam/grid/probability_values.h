#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace laserslam {

// Cells store log-odds l = log(p / (1 - p)) in 15-bit fixed point (Cartographer stores its
// probabilities the same way): 0 means "never observed", 1..32767 encode l = (v - 16384) / 2048,
// so l covers about [-8, 8). The top bit is free for a per-scan update marker.
using CellValue = std::uint16_t;

inline constexpr CellValue kUnknownCell = 0;
inline constexpr CellValue kUpdateMarker = 1U << 15U;
inline constexpr double kLogOddsScale = 2048.0;
inline constexpr int kLogOddsZero = 16384;

inline double log_odds_from_probability(double p) { return std::log(p / (1.0 - p)); }
inline double probability_from_log_odds(double l) { return 1.0 / (1.0 + std::exp(-l)); }

inline CellValue cell_value_from_log_odds(double log_odds) {
  const long v = std::lround(log_odds * kLogOddsScale) + kLogOddsZero;
  return static_cast<CellValue>(v < 1 ? 1 : (v > 32767 ? 32767 : v));
}

inline double log_odds_of(CellValue value) {
  return (static_cast<int>(value & ~kUpdateMarker) - kLogOddsZero) / kLogOddsScale;
}

// Probability of occupancy of a cell value; 0.5 for unknown cells.
inline double probability_of(CellValue value) {
  return (value & ~kUpdateMarker) == kUnknownCell ? 0.5
                                                  : probability_from_log_odds(log_odds_of(value));
}

// For each value v, the value after adding `log_odds_change` (clamped to [min, max] log-odds),
// with the update marker set. Unknown cells start from log-odds 0 (p = 0.5).
std::vector<CellValue> make_update_table(double log_odds_change, double min_log_odds,
                                         double max_log_odds);

}  // namespace laserslam

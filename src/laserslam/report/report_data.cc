#include "laserslam/report/report_data.h"

#include <array>
#include <cmath>

namespace laserslam {

std::uint8_t report_cell_byte(double p, double occupied_probability, double free_probability) {
  int q = static_cast<int>(std::lround(254.0 * p));
  // The page tests byte / 254 against the thresholds as cell_state() tests p: keep the class.
  const auto fraction = [](int byte) { return byte / 254.0; };
  if (p > occupied_probability) {
    while (q < 254 && !(fraction(q) > occupied_probability)) ++q;
  } else {
    while (q > 0 && fraction(q) > occupied_probability) --q;
  }
  if (p < free_probability) {
    while (q > 0 && !(fraction(q) < free_probability)) --q;
  } else {
    while (q < 254 && fraction(q) < free_probability) ++q;
  }
  return static_cast<std::uint8_t>(q < 0 ? 0 : (q > 254 ? 254 : q));
}

std::string metric_unit(const std::string& key) {
  // Longest suffixes first: "_m2" before "_m", "_per_second" before "_s".
  static const std::array<std::pair<const char*, const char*>, 17> kSuffixes{{
      {"_per_second", "1/s"},
      {"_mib", "MiB"},
      {"_kib", "KiB"},
      {"_deg2", "deg²"},
      {"_deg", "deg"},
      {"_rad", "rad"},
      {"_m2", "m²"},
      {"_mm", "mm"},
      {"_cm", "cm"},
      {"_km", "km"},
      {"_ms", "ms"},
      {"_hz", "Hz"},
      {"_percent", "%"},
      {"_fraction", "–"},
      {"_mps", "m/s"},
      {"_s", "s"},
      {"_m", "m"},
  }};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string s(suffix);
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) {
      return unit;
    }
  }
  return "";
}

}  // namespace laserslam

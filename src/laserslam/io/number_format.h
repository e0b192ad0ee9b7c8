#pragma once

#include <string>

namespace laserslam {

// Shortest text that reads back as exactly the same value (std::to_chars), for files that must
// round-trip (CARMEN logs, map.yaml, markers).
std::string format_number(double value);
std::string format_number(float value);

// `decimals` digits after the point (printf's %.*f), for reports and tables read by people.
std::string format_fixed(double value, int decimals = 2);

}  // namespace laserslam

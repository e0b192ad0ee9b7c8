#pragma once

#include <cstdio>
#include <string>

namespace laserslam {

// A time stamp or duration for a message: "12.345 s" (milliseconds, the logs' stamp resolution).
inline std::string seconds_text(double t_s) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.3f s", t_s);
  return text;
}

}  // namespace laserslam

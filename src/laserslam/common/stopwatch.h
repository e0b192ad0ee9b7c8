#pragma once

#include <chrono>

namespace laserslam {

// Seconds of the steady clock since `start` (run times for metrics.json and statistics).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Seconds of the steady clock (latency, time-outs, flush intervals; not a time stamp).
inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace laserslam

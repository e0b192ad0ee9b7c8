#pragma once

#include <cstddef>
#include <functional>

namespace laserslam {

// The core library never prints; long jobs report through this callback and the CLI decides
// whether to draw a progress line (on a TTY) or to stay quiet (when piped).
struct ProgressUpdate {
  std::size_t done = 0;    // items (usually scans) processed so far
  std::size_t total = 0;   // 0 when unknown
  double fraction = -1.0;  // fraction of the input consumed, in [0, 1], or -1 when unknown
};

using ProgressCallback = std::function<void(const ProgressUpdate&)>;

}  // namespace laserslam

#pragma once

namespace laserslam {

// Where a correlative search looks: ± linear_m in x and y and ± angular_rad in heading around
// an initial pose (an angular window of π or more is the whole circle).
struct SearchWindow {
  double linear_m = 0.0;
  double angular_rad = 0.0;
};

}  // namespace laserslam

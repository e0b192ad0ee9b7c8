#pragma once

#include <cstddef>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// The beam of `scan` nearest to angle `angle_rad` (laser frame), or -1 when the angle lies
// outside its fan by more than half a beam. Emulators use it to serve a simulated scan at the
// beam grid a driver asked for (another resolution or sector).
long nearest_beam(const LaserScan& scan, double angle_rad);

}  // namespace laserslam

#pragma once

#include <Eigen/Core>

#include "laserslam/common/random.h"
#include "laserslam/geometry/local_tangent_plane.h"
#include "laserslam/sensors/gps_fix.h"

namespace laserslam {

// A GPS receiver (RTK-class by default) reporting NMEA GGA fixes. The world frame is the local
// east-north-up plane at the origin, so world x is east and y north. Errors: white Gaussian
// noise per fix (horizontal per axis, vertical) and, with a small probability, an outlier
// (multipath) displaced by outlier_error_m in a random horizontal direction.
struct GpsModelOptions {
  bool enabled = true;
  double rate_hz = 5.0;
  double horizontal_noise_m = 0.02;  // sigma per horizontal axis
  double vertical_noise_m = 0.04;
  double outlier_probability = 0.0;
  double outlier_error_m = 3.0;
  int fix_quality = 4;  // NMEA: 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float
  int satellites = 12;
  double hdop = 0.8;
  double origin_latitude_deg = 48.137;
  double origin_longitude_deg = 11.575;
  double origin_altitude_m = 520.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz);
    v("horizontal_noise_m", horizontal_noise_m);
    v("vertical_noise_m", vertical_noise_m);
    v("outlier_probability", outlier_probability);
    v("outlier_error_m", outlier_error_m);
    v("fix_quality", fix_quality);
    v("satellites", satellites);
    v("hdop", hdop);
    v("origin_latitude_deg", origin_latitude_deg);
    v("origin_longitude_deg", origin_longitude_deg);
    v("origin_altitude_m", origin_altitude_m);
  }
  void validate() const;
  GeodeticPoint origin() const {
    return {origin_latitude_deg, origin_longitude_deg, origin_altitude_m};
  }
};

class GpsSimulator {
 public:
  GpsSimulator(const GpsModelOptions& options, Rng rng);

  // Fix for an antenna at `antenna_world_m` (ENU metres from the origin).
  GpsFix fix(const Eigen::Vector3d& antenna_world_m, double timestamp_s);
  const LocalTangentPlane& plane() const { return plane_; }
  std::size_t outliers() const { return outliers_; }

 private:
  GpsModelOptions options_;
  LocalTangentPlane plane_;
  Rng rng_;
  std::size_t outliers_ = 0;
};

}  // namespace laserslam

#pragma once

#include <filesystem>
#include <string>

#include "laserslam/io/atomic_file.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Writes measurements as a CARMEN log that CarmenReader reads back identically. Scans whose
// geometry CARMEN's FLASER/RLASER implies (flaser_geometry, default maximum range, no
// intensities) are written as FLASER/RLASER; all others as ROBOTLASER1, which carries the beam
// geometry explicitly. The file appears only on commit() (atomic write).
class CarmenWriter {
 public:
  explicit CarmenWriter(const std::filesystem::path& path, double flaser_range_max_m = 40.0);

  void write_comment(const std::string& text);
  void write_param(const std::string& name, const std::string& value);
  void write(const Measurement& measurement);
  void commit() { file_.commit(); }

 private:
  void write_scan(const LaserScan& scan);
  void write_stamp(double timestamp_s);

  AtomicFile file_;
  double flaser_range_max_m_;
};

}  // namespace laserslam

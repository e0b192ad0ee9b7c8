#pragma once

#include <filesystem>
#include <string>

#include "laserslam/io/atomic_file.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// One measurement as a CARMEN line (with its newline), as CarmenWriter writes it; empty for
// measurements CARMEN has no message for.
std::string carmen_line(const Measurement& measurement, double flaser_range_max_m = 40.0);
// The comment lines a CARMEN log written by laserslam starts with.
std::string carmen_header();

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
  AtomicFile file_;
  double flaser_range_max_m_;
};

}  // namespace laserslam

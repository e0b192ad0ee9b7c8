#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/io/line_reader.h"
#include "laserslam/io/text_fields.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct CarmenReaderOptions {
  // Count malformed lines and go on instead of stopping at the first one.
  bool skip_bad_lines = false;
  // FLASER/RLASER lines carry no maximum range. It comes from PARAM robot_front_laser_max /
  // robot_rear_laser_max when the log has it, else from this default. SICK LMS logs mark "no
  // echo" with a code beyond the usable range: 81.83 (Intel), 81.91 (CSAIL, FR079), 50.0 (ACES),
  // 51.06 (MIT Killian); 40 m treats all of them as no-returns and keeps every real reading.
  double default_range_max_m = 40.0;
  // When > 0, replaces every scan's range_max_m (the CLI's --range-max).
  double range_max_override_m = 0.0;
  double range_min_m = 0.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("skip_bad_lines", skip_bad_lines);
    v("default_range_max_m", default_range_max_m);
    v("range_max_override_m", range_max_override_m);
    v("range_min_m", range_min_m);
  }
  void validate() const;
};

struct CarmenStatistics {
  std::size_t lines = 0;
  std::size_t comment_lines = 0;
  std::map<std::string, std::size_t> messages;  // parsed messages by type (PARAM included)
  std::map<std::string, std::size_t> unknown;   // skipped lines by unknown type
  std::size_t bad_lines = 0;
  std::vector<std::string> first_bad_line_errors;  // at most 10
  std::size_t unknown_lines() const;
};

// Streams a CARMEN log (plain or .gz): FLASER, RLASER, ROBOTLASER1, RAWLASER1..4, ODOM,
// TRUEPOS, IMU (CARMEN xsens layout), NMEAGGA, GIMBAL (laserslam's) and PARAM lines; comments (#)
// and unknown types are skipped and counted. Time stamps are the ipc_timestamp field, the one
// CARMEN tools and the SLAM benchmark relations use. A malformed line throws InputError (file:line:
// TYPE: problem) unless skip_bad_lines is set. A text file that is no CARMEN log (no line of a
// known type among its first kCarmenRecognitionLines lines that are not comments, or in the whole
// of a shorter file) throws InputError "not a laser log".
inline constexpr std::size_t kCarmenRecognitionLines = 100;

class CarmenReader : public MeasurementSource {
 public:
  // `follow`: a plain-text log still being written (LineReader's follow mode); next() returns
  // nullopt at the end of what is complete so far and may be called again later.
  explicit CarmenReader(std::string path, CarmenReaderOptions options = {}, bool follow = false);

  std::optional<Measurement> next() override;
  double fraction_consumed() const override { return lines_.fraction_consumed(); }
  std::string name() const override { return lines_.path(); }
  // Line of the measurement next() returned last (1-based), for messages about it.
  std::size_t line_number() const { return lines_.line_number(); }

  const CarmenStatistics& statistics() const { return statistics_; }
  const std::map<std::string, std::string>& parameters() const { return parameters_; }

 private:
  std::optional<Measurement> parse(const TextFields& fields);
  void parse_param(const TextFields& fields);
  LaserScan parse_flaser(const TextFields& fields, bool rear) const;
  // Throws "not a laser log" when nothing read so far was CARMEN (at_end: the whole file was).
  void refuse_unless_carmen(bool at_end) const;

  LineReader lines_;
  CarmenReaderOptions options_;
  bool follow_;
  CarmenStatistics statistics_;
  std::map<std::string, std::string> parameters_;
};

// Beam geometry CARMEN implies for an FLASER/RLASER line of `beams` readings (GMapping's
// convention): 180/181 beams at 1°, 360/361 at 0.5°, otherwise 180° spread; first beam at -90°.
struct FlaserGeometry {
  double angle_min_rad;
  double angle_increment_rad;
};
FlaserGeometry flaser_geometry(std::size_t beams);

}  // namespace laserslam

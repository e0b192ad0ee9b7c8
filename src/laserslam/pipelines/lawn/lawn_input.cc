#include "laserslam/pipelines/lawn/lawn_input.h"

#include <algorithm>
#include <map>

#include "laserslam/common/error.h"
#include "laserslam/common/seconds_text.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/carmen_reader.h"

namespace laserslam {
namespace {

struct StampedTilt {
  double timestamp_s;
  double tilt_rad;
};

// The tilt in force at each scan: the latest GIMBAL state at or before its time. Sorts both.
void assign_tilts(LawnInput& input, std::vector<StampedTilt>& tilts) {
  const auto by_time = [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; };
  std::stable_sort(tilts.begin(), tilts.end(), by_time);
  std::stable_sort(input.fixes.begin(), input.fixes.end(), by_time);
  std::stable_sort(input.imu.begin(), input.imu.end(), by_time);
  std::stable_sort(
      input.scans.begin(), input.scans.end(),
      [](const LawnScan& a, const LawnScan& b) { return a.scan.timestamp_s < b.scan.timestamp_s; });
  for (auto& lawn_scan : input.scans) {
    const auto after =
        std::upper_bound(tilts.begin(), tilts.end(), lawn_scan.scan.timestamp_s,
                         [](double t, const StampedTilt& tilt) { return t < tilt.timestamp_s; });
    if (after != tilts.begin()) lawn_scan.tilt_rad = std::prev(after)->tilt_rad;
  }
}

// Sorts one measurement into the lawn job's streams; `where` and `line` locate a scan for the
// errors of later stages.
void add_measurement(Measurement measurement, const std::string& where, std::size_t line,
                     LawnInput& input, std::vector<StampedTilt>& tilts) {
  if (auto* scan = std::get_if<LaserScan>(&measurement)) {
    input.scans.push_back({std::move(*scan), std::nullopt, where, line});
  } else if (const auto* gimbal = std::get_if<GimbalState>(&measurement)) {
    tilts.push_back({gimbal->timestamp_s, gimbal->tilt_rad});
  } else if (const auto* fix = std::get_if<GpsFix>(&measurement)) {
    input.fixes.push_back(*fix);
  } else if (const auto* imu = std::get_if<ImuSample>(&measurement)) {
    input.imu.push_back(*imu);
  }
}

}  // namespace

void LawnInputOptions::validate() const {
  require(!laser_log.empty(), "laser_log", "must name a file");
  require_non_negative(range_max_override_m, "range_max_override_m");
}

LawnInput read_lawn_input(const std::filesystem::path& directory, const LawnInputOptions& options) {
  options.validate();
  LawnInput input;
  std::vector<StampedTilt> tilts;
  const auto laser_path = directory / options.laser_log;
  input.scans_name = laser_path.string();
  std::vector<std::filesystem::path> files = {laser_path};
  for (const auto& name : {options.gps_log, options.imu_log}) {
    if (name.empty() || name == options.laser_log) continue;
    if (std::filesystem::exists(directory / name)) files.push_back(directory / name);
  }
  for (const auto& file : files) {
    CarmenReaderOptions reader_options;
    reader_options.range_max_override_m = options.range_max_override_m;
    CarmenReader reader(file.string(), reader_options);
    std::map<std::string, double> last_time;  // per message type, to catch time going back
    while (auto measurement = reader.next()) {
      const double t = timestamp_of(*measurement);
      const std::string type = std::visit(
          [](const auto& m) -> std::string {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, LaserScan>) return m.sensor;
            if constexpr (std::is_same_v<M, GimbalState>) return "GIMBAL";
            if constexpr (std::is_same_v<M, GpsFix>) return "NMEAGGA";
            if constexpr (std::is_same_v<M, ImuSample>) return "IMU";
            return "other";
          },
          *measurement);
      const auto previous = last_time.find(type);
      if (previous != last_time.end() && t < previous->second) {
        throw InputError(file.string(), reader.line_number(), type,
                         "time goes backwards: t=" + seconds_text(t) +
                             " after t=" + seconds_text(previous->second));
      }
      last_time[type] = t;
      add_measurement(std::move(*measurement), file.string(), reader.line_number(), input, tilts);
    }
  }
  if (input.scans.empty()) throw InputError(laser_path.string(), 0, "", "log holds no laser scans");
  assign_tilts(input, tilts);
  return input;
}

LawnInput collect_lawn_input(MeasurementSource& source) {
  LawnInput input;
  input.scans_name = source.name();
  std::vector<StampedTilt> tilts;
  while (auto measurement = source.next()) {
    const bool is_scan = std::holds_alternative<LaserScan>(*measurement);
    add_measurement(std::move(*measurement), source.name(), is_scan ? input.scans.size() + 1 : 0,
                    input, tilts);
  }
  if (input.scans.empty()) throw InputError(source.name(), 0, "", "source holds no laser scans");
  assign_tilts(input, tilts);
  return input;
}

}  // namespace laserslam

#include "laserslam/eval/trajectory_file.h"

#include <charconv>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/bag_file.h"
#include "laserslam/io/line_reader.h"
#include "laserslam/io/text_fields.h"
#include "laserslam/io/tum_file.h"

namespace laserslam {
namespace {

// A TUM file's first data line starts with a number; a log's lines start with a message type.
bool looks_like_tum(const std::filesystem::path& path) {
  LineReader reader(path.string());
  while (const auto line = reader.next_line()) {
    const TextFields fields(*line, reader.path(), reader.line_number());
    if (fields.size() == 0 || fields[0].front() == '#') continue;
    const std::string_view first = fields[0];
    double value = 0.0;
    const auto [end, error] = std::from_chars(first.data(), first.data() + first.size(), value);
    return error == std::errc() && end == first.data() + first.size();
  }
  return true;  // empty: read_tum gives the "no poses" error below
}

Trajectory read_log_poses(const std::filesystem::path& path, const TrajectoryFileOptions& options) {
  auto source = open_log(path.string(), options.log);
  Trajectory trajectory;
  std::string sensor = options.scan_sensor;
  while (auto measurement = source->next()) {
    const auto* scan = std::get_if<LaserScan>(&*measurement);
    if (scan == nullptr) continue;
    if (sensor.empty()) sensor = scan->sensor;
    if (scan->sensor != sensor) continue;
    const auto& pose =
        options.log_pose == LogPose::kLogged ? scan->laser_pose : scan->odometry_pose;
    if (!pose) {
      char text[128];
      std::snprintf(text, sizeof(text), "scan at %.6f s carries no %s pose", scan->timestamp_s,
                    options.log_pose == LogPose::kLogged ? "logged" : "odometry");
      throw InputError(source->name(), 0, sensor, text);
    }
    trajectory.push_back({scan->timestamp_s, *pose});
  }
  return trajectory;
}

}  // namespace

void TrajectoryFileOptions::validate() const { validate_nested(log, "log"); }

TrajectoryFile read_trajectory_file(const std::filesystem::path& path,
                                    const TrajectoryFileOptions& options) {
  options.validate();
  TrajectoryFile file;
  file.path = path.string();
  if (!is_ros_bag(path) && looks_like_tum(path)) {
    file.format = "tum";
    file.poses = read_tum(path);
  } else {
    file.format = "log";
    file.poses = read_log_poses(path, options);
  }
  if (file.poses.empty()) {
    throw InputError(file.path, 0, "",
                     file.format == "tum"
                         ? "trajectory holds no poses"
                         : "log holds no scans" +
                               (options.scan_sensor.empty() ? std::string()
                                                            : " of sensor " + options.scan_sensor) +
                               " to take poses from");
  }
  return file;
}

}  // namespace laserslam

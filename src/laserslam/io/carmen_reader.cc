#include "laserslam/io/carmen_reader.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

constexpr std::size_t kMaxRememberedErrors = 10;
constexpr std::size_t kMaxBeams = 100000;

// Reads `count` ranges starting at field `first`.
std::vector<float> read_ranges(const TextFields& fields, std::size_t first, std::size_t count) {
  std::vector<float> ranges(count);
  for (std::size_t i = 0; i < count; ++i) {
    ranges[i] = fields.range(first + i, "range " + std::to_string(i));
  }
  return ranges;
}

std::size_t read_count(const TextFields& fields, std::size_t index, std::string_view name) {
  const long count = fields.integer(index, name);
  if (count < 0 || static_cast<std::size_t>(count) > kMaxBeams) {
    fields.fail(std::string(name) + ": " + std::to_string(count) + " is not a valid count");
  }
  return static_cast<std::size_t>(count);
}

// "expected N ranges, got K" when the line length does not match the declared beam count.
void require_beam_count(const TextFields& fields, std::size_t beams, std::size_t fixed_fields) {
  const std::size_t expected = beams + fixed_fields;
  if (fields.size() == expected) return;
  if (fields.size() > fixed_fields) {
    fields.fail("expected " + std::to_string(beams) + " ranges, got " +
                std::to_string(fields.size() - fixed_fields));
  }
  fields.fail("truncated line: expected " + std::to_string(expected) + " fields, got " +
              std::to_string(fields.size()));
}

Pose2 read_pose(const TextFields& fields, std::size_t index, std::string_view prefix) {
  const std::string p(prefix);
  return {fields.number(index, p + "x"), fields.number(index + 1, p + "y"),
          fields.number(index + 2, p + "theta")};
}

// The head shared by ROBOTLASERn and RAWLASERn: laser_type start_angle fov resolution max_range
// accuracy remission_mode n [ranges] m [remissions], then `trailing_fields` more.
struct CarmenLaserHead {
  LaserScan scan;
  std::size_t after_remissions = 0;  // index of the first field after the remissions
};

CarmenLaserHead read_laser_head(const TextFields& fields, std::string type,
                                std::size_t trailing_fields) {
  fields.require_at_least(9, "header");
  const std::size_t beams = read_count(fields, 8, "num_readings");
  fields.require_at_least(10 + beams, "ranges and num_remissions");
  const std::size_t remissions = read_count(fields, 9 + beams, "num_remissions");
  require_beam_count(fields, beams, remissions + 10 + trailing_fields);
  CarmenLaserHead head;
  head.scan.sensor = std::move(type);
  head.scan.angle_min_rad = fields.number(2, "start_angle");
  head.scan.angle_increment_rad = fields.number(4, "angular_resolution");
  head.scan.range_max_m = fields.number(5, "maximum_range");
  head.scan.ranges_m = read_ranges(fields, 9, beams);
  for (std::size_t i = 0; i < remissions; ++i) {
    head.scan.intensities.push_back(fields.single(10 + beams + i, "remission"));
  }
  head.after_remissions = 10 + beams + remissions;
  return head;
}

double param_number(const std::map<std::string, std::string>& parameters, const std::string& key,
                    double fallback) {
  const auto it = parameters.find(key);
  if (it == parameters.end()) return fallback;
  double value = fallback;
  const auto& text = it->second;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && std::isfinite(value) ? value : fallback;
}

}  // namespace

void CarmenReaderOptions::validate() const {
  require_positive(default_range_max_m, "default_range_max_m");
  require_non_negative(range_max_override_m, "range_max_override_m");
  require_non_negative(range_min_m, "range_min_m");
}

std::size_t CarmenStatistics::unknown_lines() const {
  std::size_t total = 0;
  for (const auto& [type, count] : unknown) total += count;
  return total;
}

FlaserGeometry flaser_geometry(std::size_t beams) {
  constexpr double kPi = std::numbers::pi;
  double increment = 0.0;
  if (beams == 180 || beams == 181) {
    increment = kPi / 180.0;
  } else if (beams == 360 || beams == 361) {
    increment = kPi / 360.0;
  } else if (beams > 1) {
    increment =
        (beams % 2 == 1) ? kPi / static_cast<double>(beams - 1) : kPi / static_cast<double>(beams);
  }
  return {-kPi / 2.0, increment};
}

CarmenReader::CarmenReader(std::string path, CarmenReaderOptions options, bool follow)
    : lines_(std::move(path), follow), options_(options), follow_(follow) {
  options_.validate();
}

void CarmenReader::refuse_unless_carmen(bool at_end) const {
  const std::size_t unknown = statistics_.unknown_lines();
  if (!statistics_.messages.empty() || statistics_.bad_lines > 0 || unknown == 0) return;
  if (!at_end && unknown < kCarmenRecognitionLines) return;
  throw InputError(
      lines_.path(), at_end ? 0 : lines_.line_number(), "",
      std::string("not a laser log: ") +
          (at_end ? "no line" : "none of the first " + std::to_string(unknown) + " lines") +
          " is a CARMEN message (FLASER, ROBOTLASER1, ODOM, ...), and it is no ROS 1 "
          "or ROS 2 bag");
}

std::optional<Measurement> CarmenReader::next() {
  while (const auto line = lines_.next_line()) {
    ++statistics_.lines;
    const TextFields fields(*line, lines_.path(), lines_.line_number());
    if (fields.size() == 0) continue;
    if (fields[0].front() == '#') {
      ++statistics_.comment_lines;
      continue;
    }
    try {
      auto measurement = parse(fields);
      if (measurement) return measurement;
    } catch (const InputError& error) {
      if (!options_.skip_bad_lines) throw;
      ++statistics_.bad_lines;
      if (statistics_.first_bad_line_errors.size() < kMaxRememberedErrors) {
        statistics_.first_bad_line_errors.emplace_back(error.what());
      }
    }
    refuse_unless_carmen(false);
  }
  if (!follow_) refuse_unless_carmen(true);
  return std::nullopt;
}

namespace {

LaserScan parse_robotlaser(const TextFields& fields, const std::string& type) {
  // ... laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv forward_safety_dist
  //   side_safety_dist turn_axis ipc_timestamp host logger_timestamp
  auto [scan, poses] = read_laser_head(fields, type, 14);
  scan.laser_pose = read_pose(fields, poses, "laser_pose_");
  scan.odometry_pose = read_pose(fields, poses + 3, "robot_pose_");
  scan.laser_offset = Pose2::between(*scan.odometry_pose, *scan.laser_pose);
  scan.timestamp_s = fields.number(poses + 11, "ipc_timestamp");
  return scan;
}

LaserScan parse_rawlaser(const TextFields& fields, const std::string& type) {
  // ... ipc_timestamp host logger_timestamp
  auto [scan, tail] = read_laser_head(fields, type, 3);
  scan.timestamp_s = fields.number(tail, "ipc_timestamp");
  return scan;
}

Odometry parse_odom(const TextFields& fields) {
  // ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
  fields.require_exactly(10, "x y theta tv rv accel ipc_timestamp host logger_timestamp");
  Odometry odometry;
  odometry.pose = read_pose(fields, 1, "");
  odometry.translational_velocity_mps = fields.number(4, "tv");
  odometry.rotational_velocity_radps = fields.number(5, "rv");
  odometry.timestamp_s = fields.number(7, "ipc_timestamp");
  return odometry;
}

TruePose parse_truepos(const TextFields& fields) {
  // TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ipc_timestamp host logger_ts
  fields.require_exactly(10,
                         "true_x true_y true_theta odom_x odom_y odom_theta ipc_timestamp "
                         "host logger_timestamp");
  TruePose truth;
  truth.pose = read_pose(fields, 1, "true_");
  truth.odometry_pose = read_pose(fields, 4, "odom_");
  truth.timestamp_s = fields.number(7, "ipc_timestamp");
  return truth;
}

ImuSample parse_imu(const TextFields& fields) {
  // IMU accX accY accZ q0 q1 q2 q3 magX magY magZ gyroX gyroY gyroZ ipc_timestamp host logger
  fields.require_exactly(17,
                         "acc[3] quaternion[4] mag[3] gyro[3] ipc_timestamp host "
                         "logger_timestamp");
  ImuSample imu;
  imu.linear_acceleration_mps2 = {fields.number(1, "accX"), fields.number(2, "accY"),
                                  fields.number(3, "accZ")};
  const Eigen::Quaterniond q(fields.number(4, "q0"), fields.number(5, "q1"), fields.number(6, "q2"),
                             fields.number(7, "q3"));
  // All zero: the IMU gives no orientation. Near-unit quaternions are kept bit for bit.
  if (q.norm() > 1e-9) {
    imu.orientation = std::abs(q.norm() - 1.0) < 1e-12 ? q : q.normalized();
  }
  imu.magnetic_field = {fields.number(8, "magX"), fields.number(9, "magY"),
                        fields.number(10, "magZ")};
  imu.angular_velocity_radps = {fields.number(11, "gyroX"), fields.number(12, "gyroY"),
                                fields.number(13, "gyroZ")};
  imu.timestamp_s = fields.number(14, "ipc_timestamp");
  return imu;
}

GpsFix parse_nmea_gga(const TextFields& fields) {
  // NMEAGGA gpsnr utc latitude lat_orient longitude long_orient gps_quality num_satellites
  //   hdop sea_level altitude geo_sea_level geo_sep data_age ipc_timestamp host logger_ts
  fields.require_exactly(18,
                         "gpsnr utc lat N/S lon E/W quality satellites hdop sea_level "
                         "altitude geo_sea_level geo_sep data_age ipc_timestamp host "
                         "logger_timestamp");
  GpsFix fix;
  const auto north = fields.text(4, "lat_orient");
  const auto east = fields.text(6, "long_orient");
  if (north != "N" && north != "S") fields.fail("lat_orient: expected N or S");
  if (east != "E" && east != "W") fields.fail("long_orient: expected E or W");
  fix.latitude_deg = fields.number(3, "latitude") * (north == "S" ? -1.0 : 1.0);
  fix.longitude_deg = fields.number(5, "longitude") * (east == "W" ? -1.0 : 1.0);
  if (std::abs(fix.latitude_deg) > 90.0) fields.fail("latitude: out of range");
  if (std::abs(fix.longitude_deg) > 180.0) fields.fail("longitude: out of range");
  fix.fix_quality = static_cast<int>(fields.integer(7, "gps_quality"));
  fix.satellites = static_cast<int>(fields.integer(8, "num_satellites"));
  fix.hdop = fields.number(9, "hdop");
  fix.altitude_m = fields.number(11, "altitude");
  fix.timestamp_s = fields.number(15, "ipc_timestamp");
  return fix;
}

GimbalState parse_gimbal(const TextFields& fields) {
  // GIMBAL tilt_rad ipc_timestamp host logger_timestamp (laserslam's line for gimbal tilt)
  fields.require_exactly(5, "tilt_rad ipc_timestamp host logger_timestamp");
  GimbalState gimbal;
  gimbal.tilt_rad = fields.number(1, "tilt_rad");
  gimbal.timestamp_s = fields.number(2, "ipc_timestamp");
  return gimbal;
}

}  // namespace

std::optional<Measurement> CarmenReader::parse(const TextFields& fields) {
  const std::string type(fields.type());
  std::optional<Measurement> result;
  if (type == "FLASER" || type == "RLASER") {
    result = parse_flaser(fields, type == "RLASER");
  } else if (type == "ROBOTLASER1" || type == "ROBOTLASER2") {
    result = parse_robotlaser(fields, type);
  } else if (type.starts_with("RAWLASER") && type.size() == 9) {
    result = parse_rawlaser(fields, type);
  } else if (type == "ODOM") {
    result = parse_odom(fields);
  } else if (type == "TRUEPOS") {
    result = parse_truepos(fields);
  } else if (type == "IMU") {
    result = parse_imu(fields);
  } else if (type == "NMEAGGA") {
    result = parse_nmea_gga(fields);
  } else if (type == "GIMBAL") {
    result = parse_gimbal(fields);
  } else if (type == "PARAM") {
    parse_param(fields);
  } else {
    ++statistics_.unknown[type];
    return std::nullopt;
  }
  if (result) {
    if (auto* scan = std::get_if<LaserScan>(&*result)) {
      scan->range_min_m = options_.range_min_m;
      if (options_.range_max_override_m > 0.0) scan->range_max_m = options_.range_max_override_m;
    }
  }
  ++statistics_.messages[type];
  return result;
}

void CarmenReader::parse_param(const TextFields& fields) {
  fields.require_at_least(3, "name value");
  parameters_[std::string(fields[1])] = std::string(fields[2]);
}

LaserScan CarmenReader::parse_flaser(const TextFields& fields, bool rear) const {
  // FLASER num_readings [range_readings] x y theta odom_x odom_y odom_theta ipc_timestamp
  //   ipc_hostname logger_timestamp
  fields.require_at_least(2, "num_readings");
  const std::size_t beams = read_count(fields, 1, "num_readings");
  require_beam_count(fields, beams, 11);
  LaserScan scan;
  scan.sensor = rear ? "RLASER" : "FLASER";
  const FlaserGeometry geometry = flaser_geometry(beams);
  scan.angle_min_rad = geometry.angle_min_rad;
  scan.angle_increment_rad = geometry.angle_increment_rad;
  scan.range_max_m =
      param_number(parameters_, rear ? "robot_rear_laser_max" : "robot_front_laser_max",
                   options_.default_range_max_m);
  scan.ranges_m = read_ranges(fields, 2, beams);
  scan.laser_pose = read_pose(fields, 2 + beams, "");
  scan.odometry_pose = read_pose(fields, 5 + beams, "odom_");
  const double offset =
      param_number(parameters_, rear ? "robot_rearlaser_offset" : "robot_frontlaser_offset", 0.0);
  scan.laser_offset = rear ? Pose2(-offset, 0.0, std::numbers::pi) : Pose2(offset, 0.0, 0.0);
  scan.timestamp_s = fields.number(8 + beams, "ipc_timestamp");
  return scan;
}

}  // namespace laserslam

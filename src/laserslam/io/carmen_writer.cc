#include "laserslam/io/carmen_writer.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/number_format.h"

namespace laserslam {
namespace {

constexpr const char* kHost = "laserslam";

bool has_flaser_geometry(const LaserScan& scan, double flaser_range_max_m) {
  const FlaserGeometry geometry = flaser_geometry(scan.size());
  return scan.intensities.empty() && scan.range_min_m == 0.0 &&
         scan.angle_min_rad == geometry.angle_min_rad &&
         scan.angle_increment_rad == geometry.angle_increment_rad &&
         scan.range_max_m == flaser_range_max_m &&
         (scan.sensor == "FLASER" || scan.sensor == "RLASER");
}

void write_stamp(std::ostream& out, double timestamp_s) {
  const std::string stamp = format_number(timestamp_s);
  out << " " << stamp << " " << kHost << " " << stamp << "\n";
}

void write_pose(std::ostream& out, const Pose2& p) {
  out << " " << format_number(p.x()) << " " << format_number(p.y()) << " "
      << format_number(p.theta());
}

void write_scan(std::ostream& out, const LaserScan& scan, double flaser_range_max_m) {
  if (!scan.beam_angles_rad.empty()) {
    throw std::invalid_argument("CARMEN cannot hold a scan with irregular beam angles");
  }
  const Pose2 laser_pose = scan.laser_pose.value_or(Pose2());
  const Pose2 robot_pose = scan.odometry_pose.value_or(laser_pose * scan.laser_offset.inverse());
  if (has_flaser_geometry(scan, flaser_range_max_m)) {
    out << scan.sensor << " " << scan.size();
    for (const float range : scan.ranges_m) out << " " << format_number(range);
    write_pose(out, laser_pose);
    write_pose(out, robot_pose);
  } else {
    const double fov =
        scan.angle_increment_rad * static_cast<double>(scan.size() > 0 ? scan.size() - 1 : 0);
    out << "ROBOTLASER1 0 " << format_number(scan.angle_min_rad) << " " << format_number(fov) << " "
        << format_number(scan.angle_increment_rad) << " " << format_number(scan.range_max_m)
        << " 0 0 " << scan.size();
    for (const float range : scan.ranges_m) out << " " << format_number(range);
    out << " " << scan.intensities.size();
    for (const float intensity : scan.intensities) out << " " << format_number(intensity);
    write_pose(out, laser_pose);
    write_pose(out, robot_pose);
    out << " 0 0 0 0 0";
  }
  write_stamp(out, scan.timestamp_s);
}

void write_measurement(std::ostream& out, const Measurement& measurement,
                       double flaser_range_max_m) {
  if (const auto* scan = std::get_if<LaserScan>(&measurement)) {
    write_scan(out, *scan, flaser_range_max_m);
  } else if (const auto* odometry = std::get_if<Odometry>(&measurement)) {
    out << "ODOM";
    write_pose(out, odometry->pose);
    out << " " << format_number(odometry->translational_velocity_mps) << " "
        << format_number(odometry->rotational_velocity_radps) << " 0";
    write_stamp(out, odometry->timestamp_s);
  } else if (const auto* truth = std::get_if<TruePose>(&measurement)) {
    out << "TRUEPOS";
    write_pose(out, truth->pose);
    write_pose(out, truth->odometry_pose);
    write_stamp(out, truth->timestamp_s);
  } else if (const auto* imu = std::get_if<ImuSample>(&measurement)) {
    out << "IMU";
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->linear_acceleration_mps2[i]);
    const Eigen::Quaterniond q = imu->orientation.value_or(Eigen::Quaterniond(0, 0, 0, 0));
    out << " " << format_number(q.w()) << " " << format_number(q.x()) << " " << format_number(q.y())
        << " " << format_number(q.z());
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->magnetic_field[i]);
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->angular_velocity_radps[i]);
    write_stamp(out, imu->timestamp_s);
  } else if (const auto* gimbal = std::get_if<GimbalState>(&measurement)) {
    out << "GIMBAL " << format_number(gimbal->tilt_rad);
    write_stamp(out, gimbal->timestamp_s);
  } else if (const auto* fix = std::get_if<GpsFix>(&measurement)) {
    out << "NMEAGGA 0 " << format_number(fix->timestamp_s) << " "
        << format_number(std::abs(fix->latitude_deg)) << (fix->latitude_deg < 0 ? " S " : " N ")
        << format_number(std::abs(fix->longitude_deg)) << (fix->longitude_deg < 0 ? " W " : " E ")
        << fix->fix_quality << " " << fix->satellites << " " << format_number(fix->hdop) << " 0 "
        << format_number(fix->altitude_m) << " 0 0 0";
    write_stamp(out, fix->timestamp_s);
  }
}

}  // namespace

std::string carmen_header() {
  return "# CARMEN log written by laserslam\n"
         "# message formats defined: PARAM ODOM TRUEPOS FLASER RLASER ROBOTLASER1 IMU "
         "NMEAGGA GIMBAL\n";
}

std::string carmen_line(const Measurement& measurement, double flaser_range_max_m) {
  std::ostringstream out;
  write_measurement(out, measurement, flaser_range_max_m);
  return out.str();
}

CarmenWriter::CarmenWriter(const std::filesystem::path& path, double flaser_range_max_m)
    : file_(path), flaser_range_max_m_(flaser_range_max_m) {
  file_.stream() << carmen_header();
}

void CarmenWriter::write_comment(const std::string& text) {
  file_.stream() << "# " << text << "\n";
}

void CarmenWriter::write_param(const std::string& name, const std::string& value) {
  file_.stream() << "PARAM " << name << " " << value << " 0 " << kHost << " 0\n";
}

void CarmenWriter::write(const Measurement& measurement) {
  write_measurement(file_.stream(), measurement, flaser_range_max_m_);
}

}  // namespace laserslam

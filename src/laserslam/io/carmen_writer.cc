#include "laserslam/io/carmen_writer.h"

#include <cmath>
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

}  // namespace

CarmenWriter::CarmenWriter(const std::filesystem::path& path, double flaser_range_max_m)
    : file_(path), flaser_range_max_m_(flaser_range_max_m) {
  file_.stream() << "# CARMEN log written by laserslam\n";
  file_.stream() << "# message formats defined: PARAM ODOM TRUEPOS FLASER RLASER ROBOTLASER1 IMU "
                    "NMEAGGA GIMBAL\n";
}

void CarmenWriter::write_comment(const std::string& text) {
  file_.stream() << "# " << text << "\n";
}

void CarmenWriter::write_param(const std::string& name, const std::string& value) {
  file_.stream() << "PARAM " << name << " " << value << " 0 " << kHost << " 0\n";
}

void CarmenWriter::write_stamp(double timestamp_s) {
  const std::string stamp = format_number(timestamp_s);
  file_.stream() << " " << stamp << " " << kHost << " " << stamp << "\n";
}

void CarmenWriter::write(const Measurement& measurement) {
  auto& out = file_.stream();
  const auto pose = [&out](const Pose2& p) {
    out << " " << format_number(p.x()) << " " << format_number(p.y()) << " "
        << format_number(p.theta());
  };
  if (const auto* scan = std::get_if<LaserScan>(&measurement)) {
    write_scan(*scan);
  } else if (const auto* odometry = std::get_if<Odometry>(&measurement)) {
    out << "ODOM";
    pose(odometry->pose);
    out << " " << format_number(odometry->translational_velocity_mps) << " "
        << format_number(odometry->rotational_velocity_radps) << " 0";
    write_stamp(odometry->timestamp_s);
  } else if (const auto* truth = std::get_if<TruePose>(&measurement)) {
    out << "TRUEPOS";
    pose(truth->pose);
    pose(truth->odometry_pose);
    write_stamp(truth->timestamp_s);
  } else if (const auto* imu = std::get_if<ImuSample>(&measurement)) {
    out << "IMU";
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->linear_acceleration_mps2[i]);
    const Eigen::Quaterniond q = imu->orientation.value_or(Eigen::Quaterniond(0, 0, 0, 0));
    out << " " << format_number(q.w()) << " " << format_number(q.x()) << " " << format_number(q.y())
        << " " << format_number(q.z());
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->magnetic_field[i]);
    for (int i = 0; i < 3; ++i) out << " " << format_number(imu->angular_velocity_radps[i]);
    write_stamp(imu->timestamp_s);
  } else if (const auto* gimbal = std::get_if<GimbalState>(&measurement)) {
    out << "GIMBAL " << format_number(gimbal->tilt_rad);
    write_stamp(gimbal->timestamp_s);
  } else if (const auto* fix = std::get_if<GpsFix>(&measurement)) {
    out << "NMEAGGA 0 " << format_number(fix->timestamp_s) << " "
        << format_number(std::abs(fix->latitude_deg)) << (fix->latitude_deg < 0 ? " S " : " N ")
        << format_number(std::abs(fix->longitude_deg)) << (fix->longitude_deg < 0 ? " W " : " E ")
        << fix->fix_quality << " " << fix->satellites << " " << format_number(fix->hdop) << " 0 "
        << format_number(fix->altitude_m) << " 0 0 0";
    write_stamp(fix->timestamp_s);
  }
}

void CarmenWriter::write_scan(const LaserScan& scan) {
  if (!scan.beam_angles_rad.empty()) {
    throw std::invalid_argument("CARMEN cannot hold a scan with irregular beam angles");
  }
  auto& out = file_.stream();
  const Pose2 laser_pose = scan.laser_pose.value_or(Pose2());
  const Pose2 robot_pose = scan.odometry_pose.value_or(laser_pose * scan.laser_offset.inverse());
  const auto pose = [&out](const Pose2& p) {
    out << " " << format_number(p.x()) << " " << format_number(p.y()) << " "
        << format_number(p.theta());
  };
  if (has_flaser_geometry(scan, flaser_range_max_m_)) {
    out << scan.sensor << " " << scan.size();
    for (const float range : scan.ranges_m) out << " " << format_number(range);
    pose(laser_pose);
    pose(robot_pose);
  } else {
    const double fov =
        scan.angle_increment_rad * static_cast<double>(scan.size() > 0 ? scan.size() - 1 : 0);
    out << "ROBOTLASER1 0 " << format_number(scan.angle_min_rad) << " " << format_number(fov) << " "
        << format_number(scan.angle_increment_rad) << " " << format_number(scan.range_max_m)
        << " 0 0 " << scan.size();
    for (const float range : scan.ranges_m) out << " " << format_number(range);
    out << " " << scan.intensities.size();
    for (const float intensity : scan.intensities) out << " " << format_number(intensity);
    pose(laser_pose);
    pose(robot_pose);
    out << " 0 0 0 0 0";
  }
  write_stamp(scan.timestamp_s);
}

}  // namespace laserslam

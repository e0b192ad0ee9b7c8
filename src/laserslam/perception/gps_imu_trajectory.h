#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/geometry/local_tangent_plane.h"
#include "laserslam/sensors/gps_fix.h"
#include "laserslam/sensors/imu_sample.h"

namespace laserslam {

struct GpsImuPoseOptions {
  // A scan that falls between two GPS fixes (IMU orientations) farther apart than this has no
  // pose: the platform may have moved anywhere in the gap.
  double max_gps_gap_s = 1.0;
  double max_imu_gap_s = 0.5;
  // A scan this close before the first / after the last sample takes that sample's value.
  double max_extrapolation_s = 0.05;
  // Fixes of lower NMEA quality (0 = invalid) are dropped, which may open a gap.
  int min_fix_quality = 1;
  // false: the platform stands on the ground plane z = 0 of the map (a flat lawn), so heights
  // are measured from the ground under it and GPS's vertical noise stays out of them.
  // true: z from the GPS altitude relative to the map origin.
  bool use_gps_altitude = false;
  // Heading of the IMU's world x axis, counter-clockwise from east (rad); 0 when the IMU's
  // world frame is east-north-up.
  double imu_yaw_offset_rad = 0.0;
  // GPS antenna in the body frame (m): forward, left, up.
  std::vector<double> gps_antenna_m = {0.0, 0.0, 0.0};
  // Origin of the map frame [latitude_deg, longitude_deg, altitude_m]; empty: the first valid
  // fix. A fixed origin puts runs of different days (repeated passes) in one frame.
  std::vector<double> origin_lat_lon_alt;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("max_gps_gap_s", max_gps_gap_s);
    v("max_imu_gap_s", max_imu_gap_s);
    v("max_extrapolation_s", max_extrapolation_s);
    v("min_fix_quality", min_fix_quality);
    v("use_gps_altitude", use_gps_altitude);
    v("imu_yaw_offset_rad", imu_yaw_offset_rad);
    v("gps_antenna_m", gps_antenna_m);
    v("origin_lat_lon_alt", origin_lat_lon_alt);
  }
  void validate() const;
};

// A body pose (map ← body) or, when there is none, why.
struct BodyPoseQuery {
  std::optional<Eigen::Isometry3d> map_from_body;
  std::string problem;
  // Of a mean pose: standard errors of the mean horizontal position (per axis) and heading,
  // from the scatter of the samples averaged (0 when fewer than two).
  double position_sigma_m = 0.0;
  double yaw_sigma_rad = 0.0;
};

// A value, or why there is none.
template <typename T>
struct Found {
  std::optional<T> value;
  std::string problem;
  static Found none(std::string why) { return {std::nullopt, std::move(why)}; }
};

// Known poses from GPS + IMU. The map frame is the local east-north-up plane at `origin`
// (default: options.origin_lat_lon_alt, else the first valid fix). Positions are interpolated
// linearly between the fixes around a time, orientations spherically between the IMU samples around
// it, so poses arrive at the scans' times whatever the sensors' rates.
class GpsImuTrajectory {
 public:
  GpsImuTrajectory(std::vector<GpsFix> fixes, std::vector<ImuSample> imu,
                   const GpsImuPoseOptions& options,
                   std::optional<GeodeticPoint> origin = std::nullopt);

  const LocalTangentPlane& plane() const { return plane_; }
  std::size_t fix_count() const { return fixes_.size(); }
  std::size_t orientation_count() const { return orientations_.size(); }

  BodyPoseQuery body_pose_at(double timestamp_s) const;
  // The pose of a platform standing still from t0 to t1: the mean of the fixes and of the IMU
  // orientations in the window (a static GPS average, as surveyors take). Falls back to the
  // interpolated pose at the middle when the window holds no sample.
  BodyPoseQuery mean_body_pose(double t0_s, double t1_s) const;

  // GPS antenna positions in the map frame (m) and their times, as used.
  struct Position {
    double timestamp_s;
    Eigen::Vector3d enu_m;
  };
  const std::vector<Position>& positions() const { return fixes_; }

 private:
  struct Orientation {
    double timestamp_s;
    Eigen::Quaterniond map_from_imu;
  };
  // The position or orientation at t, or why there is none ("in a gap of the GPS fixes ...").
  Found<Eigen::Vector3d> antenna_at(double t) const;
  Found<Eigen::Quaterniond> orientation_at(double t) const;
  // The mean over a window, with the standard error of the mean (position in m, heading in
  // rad; 0 with fewer than two samples); the interpolated value at the middle when the window
  // holds no sample.
  template <typename T>
  struct Mean {
    Found<T> found;
    double sigma = 0.0;
  };
  Mean<Eigen::Vector3d> mean_antenna(double t0_s, double t1_s) const;
  Mean<Eigen::Quaterniond> mean_orientation(double t0_s, double t1_s) const;
  Eigen::Isometry3d body_from(const Eigen::Vector3d& antenna_enu,
                              const Eigen::Quaterniond& orientation) const;

  GpsImuPoseOptions options_;
  LocalTangentPlane plane_;
  std::vector<Position> fixes_;
  std::vector<Orientation> orientations_;
};

}  // namespace laserslam

#include "laserslam/perception/gps_imu_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/common/seconds_text.h"
#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

GeodeticPoint choose_origin(const std::vector<GpsFix>& fixes, const GpsImuPoseOptions& options,
                            const std::optional<GeodeticPoint>& origin) {
  if (origin) return *origin;
  const auto& fixed = options.origin_lat_lon_alt;
  if (fixed.size() == 3) return {fixed[0], fixed[1], fixed[2]};
  const int min_quality = options.min_fix_quality;
  for (const auto& fix : fixes) {
    if (fix.fix_quality >= min_quality) {
      return {fix.latitude_deg, fix.longitude_deg, fix.altitude_m};
    }
  }
  return {};  // no valid fix: every pose query will say so
}

// The two samples around t in a time-sorted vector: index of the last sample at or before t.
template <typename Sample>
std::ptrdiff_t last_at_or_before(const std::vector<Sample>& samples, double t) {
  const auto after =
      std::upper_bound(samples.begin(), samples.end(), t,
                       [](double time, const Sample& s) { return time < s.timestamp_s; });
  return (after - samples.begin()) - 1;
}

// Bracketing samples of t, or the end sample within `extrapolation`; none with a reason.
template <typename Sample>
Found<std::pair<std::size_t, std::size_t>> bracket(const std::vector<Sample>& samples, double t,
                                                   double max_gap, double extrapolation,
                                                   const std::string& what,
                                                   const std::string& plural,
                                                   const std::string& gap_option) {
  using Pair = std::pair<std::size_t, std::size_t>;
  if (samples.empty()) return Found<Pair>::none("no " + what + " at all");
  const std::ptrdiff_t before = last_at_or_before(samples, t);
  if (before < 0) {
    if (samples.front().timestamp_s - t <= extrapolation) return {Pair{0, 0}, {}};
    return Found<Pair>::none("before the first " + what +
                             " (t=" + seconds_text(samples.front().timestamp_s) + ")");
  }
  const auto b = static_cast<std::size_t>(before);
  if (b + 1 >= samples.size()) {
    if (t - samples.back().timestamp_s <= extrapolation) return {Pair{b, b}, {}};
    return Found<Pair>::none("after the last " + what +
                             " (t=" + seconds_text(samples.back().timestamp_s) + ")");
  }
  if (samples[b].timestamp_s == t) return {Pair{b, b}, {}};
  const double gap = samples[b + 1].timestamp_s - samples[b].timestamp_s;
  if (gap > max_gap) {
    return Found<Pair>::none(
        "in a gap of the " + plural + " from t=" + seconds_text(samples[b].timestamp_s) +
        " to t=" + seconds_text(samples[b + 1].timestamp_s) + " (" + seconds_text(gap) + " > " +
        gap_option + " " + seconds_text(max_gap) + ")");
  }
  return {Pair{b, b + 1}, {}};
}

}  // namespace

void GpsImuPoseOptions::validate() const {
  require_positive(max_gps_gap_s, "max_gps_gap_s");
  require_positive(max_imu_gap_s, "max_imu_gap_s");
  require_non_negative(max_extrapolation_s, "max_extrapolation_s");
  require_in_range(min_fix_quality, 0, 9, "min_fix_quality");
  require(std::isfinite(imu_yaw_offset_rad), "imu_yaw_offset_rad", "must be finite");
  require(gps_antenna_m.size() == 3, "gps_antenna_m", "expected 3 numbers [x, y, z]");
  for (const double value : gps_antenna_m) {
    require(std::isfinite(value), "gps_antenna_m", "must be finite");
  }
  if (!origin_lat_lon_alt.empty()) {
    require(origin_lat_lon_alt.size() == 3, "origin_lat_lon_alt",
            "expected [latitude_deg, longitude_deg, altitude_m] or nothing");
    require(std::abs(origin_lat_lon_alt[0]) <= 90.0, "origin_lat_lon_alt", "latitude out of range");
    require(std::abs(origin_lat_lon_alt[1]) <= 180.0, "origin_lat_lon_alt",
            "longitude out of range");
    require(std::isfinite(origin_lat_lon_alt[2]), "origin_lat_lon_alt", "altitude must be finite");
  }
}

GpsImuTrajectory::GpsImuTrajectory(std::vector<GpsFix> fixes, std::vector<ImuSample> imu,
                                   const GpsImuPoseOptions& options,
                                   std::optional<GeodeticPoint> origin)
    : options_((options.validate(), options)), plane_(choose_origin(fixes, options, origin)) {
  const auto by_time = [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; };
  std::stable_sort(fixes.begin(), fixes.end(), by_time);
  std::stable_sort(imu.begin(), imu.end(), by_time);
  for (const auto& fix : fixes) {
    if (fix.fix_quality < options_.min_fix_quality) continue;
    fixes_.push_back(
        {fix.timestamp_s, plane_.to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m})});
  }
  const Eigen::Quaterniond yaw_offset(
      Eigen::AngleAxisd(options_.imu_yaw_offset_rad, Eigen::Vector3d::UnitZ()));
  for (const auto& sample : imu) {
    if (!sample.orientation) continue;
    orientations_.push_back({sample.timestamp_s, (yaw_offset * *sample.orientation).normalized()});
  }
}

Found<Eigen::Vector3d> GpsImuTrajectory::antenna_at(double t) const {
  const auto around = bracket(fixes_, t, options_.max_gps_gap_s, options_.max_extrapolation_s,
                              "GPS fix", "GPS fixes", "max_gps_gap_s");
  if (!around.value) return Found<Eigen::Vector3d>::none(around.problem);
  const auto& a = fixes_[around.value->first];
  const auto& b = fixes_[around.value->second];
  if (around.value->first == around.value->second) return {a.enu_m, {}};
  const double s = (t - a.timestamp_s) / (b.timestamp_s - a.timestamp_s);
  return {Eigen::Vector3d(a.enu_m + s * (b.enu_m - a.enu_m)), {}};
}

Found<Eigen::Quaterniond> GpsImuTrajectory::orientation_at(double t) const {
  const auto around =
      bracket(orientations_, t, options_.max_imu_gap_s, options_.max_extrapolation_s,
              "IMU orientation", "IMU orientations", "max_imu_gap_s");
  if (!around.value) return Found<Eigen::Quaterniond>::none(around.problem);
  const auto& a = orientations_[around.value->first];
  const auto& b = orientations_[around.value->second];
  if (around.value->first == around.value->second) return {a.map_from_imu, {}};
  const double s = (t - a.timestamp_s) / (b.timestamp_s - a.timestamp_s);
  return {a.map_from_imu.slerp(s, b.map_from_imu), {}};
}

Eigen::Isometry3d GpsImuTrajectory::body_from(const Eigen::Vector3d& antenna_enu,
                                              const Eigen::Quaterniond& orientation) const {
  Eigen::Isometry3d map_from_body = Eigen::Isometry3d::Identity();
  map_from_body.linear() = orientation.toRotationMatrix();
  const Eigen::Vector3d antenna(options_.gps_antenna_m[0], options_.gps_antenna_m[1],
                                options_.gps_antenna_m[2]);
  Eigen::Vector3d position = antenna_enu - map_from_body.linear() * antenna;
  if (!options_.use_gps_altitude) position.z() = 0.0;
  map_from_body.translation() = position;
  return map_from_body;
}

BodyPoseQuery GpsImuTrajectory::body_pose_at(double timestamp_s) const {
  BodyPoseQuery query;
  const auto antenna = antenna_at(timestamp_s);
  if (!antenna.value) {
    query.problem = antenna.problem;
    return query;
  }
  const auto orientation = orientation_at(timestamp_s);
  if (!orientation.value) {
    query.problem = orientation.problem;
    return query;
  }
  query.map_from_body = body_from(*antenna.value, *orientation.value);
  return query;
}

GpsImuTrajectory::Mean<Eigen::Vector3d> GpsImuTrajectory::mean_antenna(double t0_s,
                                                                       double t1_s) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector2d squares = Eigen::Vector2d::Zero();
  std::size_t fixes = 0;
  for (const auto& fix : fixes_) {
    if (fix.timestamp_s < t0_s || fix.timestamp_s > t1_s) continue;
    sum += fix.enu_m;
    squares += fix.enu_m.head<2>().cwiseAbs2();
    ++fixes;
  }
  if (fixes == 0) return {antenna_at(0.5 * (t0_s + t1_s)), 0.0};
  const double n = static_cast<double>(fixes);
  Mean<Eigen::Vector3d> mean{{Eigen::Vector3d(sum / n), {}}, 0.0};
  if (fixes > 1) {
    // Sample variance per axis (mean of the two), over n for the mean's standard error.
    const Eigen::Vector2d variance =
        (squares - n * mean.found.value->head<2>().cwiseAbs2()) / (n - 1.0);
    mean.sigma = std::sqrt(std::max(0.0, 0.5 * variance.sum()) / n);
  }
  return mean;
}

// Mean rotation of nearby unit quaternions: their sign-aligned sum, normalised (the chordal L2
// mean, exact to second order for small spreads); sigma: the standard error of the mean heading.
GpsImuTrajectory::Mean<Eigen::Quaterniond> GpsImuTrajectory::mean_orientation(double t0_s,
                                                                              double t1_s) const {
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  std::optional<Eigen::Quaterniond> reference;
  for (const auto& sample : orientations_) {
    if (sample.timestamp_s < t0_s || sample.timestamp_s > t1_s) continue;
    if (!reference) reference = sample.map_from_imu;
    const Eigen::Vector4d q = sample.map_from_imu.coeffs();
    q_sum += (q.dot(reference->coeffs()) < 0.0 ? -1.0 : 1.0) * q;
  }
  if (!reference) return {orientation_at(0.5 * (t0_s + t1_s)), 0.0};
  const Eigen::Quaterniond orientation(q_sum.normalized());
  Mean<Eigen::Quaterniond> mean{{orientation, {}}, 0.0};
  double yaw_squares = 0.0;
  std::size_t samples = 0;
  const Eigen::Vector3d mean_x = orientation * Eigen::Vector3d::UnitX();
  const double mean_yaw = std::atan2(mean_x.y(), mean_x.x());
  for (const auto& sample : orientations_) {
    if (sample.timestamp_s < t0_s || sample.timestamp_s > t1_s) continue;
    const Eigen::Vector3d x = sample.map_from_imu * Eigen::Vector3d::UnitX();
    const double d = std::remainder(std::atan2(x.y(), x.x()) - mean_yaw, 2.0 * std::numbers::pi);
    yaw_squares += d * d;
    ++samples;
  }
  if (samples > 1) {
    const double n = static_cast<double>(samples);
    mean.sigma = std::sqrt(yaw_squares / (n - 1.0) / n);
  }
  return mean;
}

BodyPoseQuery GpsImuTrajectory::mean_body_pose(double t0_s, double t1_s) const {
  // Both ends of the window must have a pose: a gap inside it is as bad as one at a scan.
  for (const double t : {t0_s, t1_s}) {
    BodyPoseQuery end = body_pose_at(t);
    if (!end.map_from_body) return end;
  }
  const Mean<Eigen::Vector3d> antenna = mean_antenna(t0_s, t1_s);
  const Mean<Eigen::Quaterniond> orientation = mean_orientation(t0_s, t1_s);
  BodyPoseQuery query;
  query.position_sigma_m = antenna.sigma;
  query.yaw_sigma_rad = orientation.sigma;
  if (!orientation.found.value) {
    query.problem = orientation.found.problem;
  } else if (!antenna.found.value) {
    query.problem = antenna.found.problem;
  }
  if (!antenna.found.value || !orientation.found.value) return query;
  query.map_from_body = body_from(*antenna.found.value, *orientation.found.value);
  return query;
}

}  // namespace laserslam

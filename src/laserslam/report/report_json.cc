#include "laserslam/report/report_json.h"

#include <cmath>

#include "laserslam/io/image_file.h"
#include "laserslam/report/base64.h"
#include "laserslam/report/report_map.h"

namespace laserslam {
namespace {

const char* role_name(TrajectoryRole role) {
  switch (role) {
    case TrajectoryRole::kEstimate:
      return "estimate";
    case TrajectoryRole::kOdometry:
      return "odometry";
    case TrajectoryRole::kTruth:
      return "truth";
    case TrajectoryRole::kReference:
      return "reference";
    case TrajectoryRole::kOther:
      break;
  }
  return "other";
}

nlohmann::json numbers(const std::vector<double>& values, int decimals) {
  nlohmann::json list = nlohmann::json::array();
  for (const double v : values) list.push_back(rounded(v, decimals));
  return list;
}

nlohmann::json pose_json(const std::optional<Pose2>& pose) {
  if (!pose) return nullptr;
  return {rounded(pose->x()), rounded(pose->y()), rounded(pose->theta(), 5)};
}

nlohmann::json trajectory_json(const ReportTrajectory& trajectory) {
  nlohmann::json t = nlohmann::json::array();
  nlohmann::json x = nlohmann::json::array();
  nlohmann::json y = nlohmann::json::array();
  nlohmann::json theta = nlohmann::json::array();
  for (const StampedPose2& pose : trajectory.poses) {
    t.push_back(rounded(pose.timestamp_s, 6));
    x.push_back(rounded(pose.pose.x()));
    y.push_back(rounded(pose.pose.y()));
    theta.push_back(rounded(pose.pose.theta(), 5));
  }
  return {
      {"name", trajectory.name}, {"role", role_name(trajectory.role)}, {"t", t}, {"x", x}, {"y", y},
      {"theta", theta}};
}

nlohmann::json point_set_json(const ReportPointSet& set) {
  nlohmann::json points = nlohmann::json::array();
  for (const ReportPoint& point : set.points) {
    nlohmann::json details = nlohmann::json::array();
    for (const auto& [name, value] : point.details) details.push_back({name, value});
    nlohmann::json reference = nullptr;
    if (point.reference_m) {
      reference = {rounded(point.reference_m->x()), rounded(point.reference_m->y())};
    }
    points.push_back({{"label", point.label},
                      {"x", rounded(point.position_m.x())},
                      {"y", rounded(point.position_m.y())},
                      {"reference", reference},
                      {"details", details}});
  }
  return {{"name", set.name}, {"color", set.color}, {"points", points}};
}

nlohmann::json shapes_json(const ReportShapes& shapes) {
  nlohmann::json polylines = nlohmann::json::array();
  for (const auto& polyline : shapes.polylines) {
    nlohmann::json flat = nlohmann::json::array();
    for (const Eigen::Vector2d& p : polyline) {
      flat.push_back(rounded(p.x()));
      flat.push_back(rounded(p.y()));
    }
    polylines.push_back(flat);
  }
  return {{"name", shapes.name},
          {"color", shapes.color},
          {"closed", shapes.closed},
          {"polylines", polylines}};
}

nlohmann::json metrics_json(const Metrics& metrics) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [key, value] : metrics.values()) {
    nlohmann::json v;
    if (const auto* d = std::get_if<double>(&value)) {
      v = std::isfinite(*d) ? nlohmann::json(*d) : nlohmann::json(nullptr);
    } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
      v = *i;
    } else if (const auto* b = std::get_if<bool>(&value)) {
      v = *b;
    } else {
      v = std::get<std::string>(value);
    }
    rows.push_back({{"key", key}, {"value", v}, {"unit", metric_unit(key)}});
  }
  return rows;
}

nlohmann::json series_json(const ReportSeries& series) {
  nlohmann::json lines = nlohmann::json::array();
  for (const ReportLine& line : series.lines) {
    lines.push_back({{"name", line.name}, {"x", numbers(line.x, 6)}, {"y", numbers(line.y, 5)}});
  }
  return {{"title", series.title}, {"x_label", series.x_label},   {"y_label", series.y_label},
          {"bars", series.bars},   {"timeline", series.timeline}, {"categories", series.categories},
          {"lines", lines}};
}

nlohmann::json image_json(const std::pair<std::string, RgbImage>& image) {
  return {{"caption", image.first}, {"png", base64_encode(encode_png(image.second))}};
}

template <typename T, typename ToJson>
nlohmann::json list_json(const std::vector<T>& items, ToJson to_json) {
  nlohmann::json list = nlohmann::json::array();
  for (const T& item : items) list.push_back(to_json(item));
  return list;
}

}  // namespace

nlohmann::json rounded(double value, int decimals) {
  if (!std::isfinite(value)) return nullptr;
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

nlohmann::json report_json(const RunReport& run) {
  return {{"title", run.title},
          {"command", run.command},
          {"frame", run.frame},
          {"map", run.map ? report_map_json(*run.map) : nlohmann::json(nullptr)},
          {"trajectories", list_json(run.trajectories, trajectory_json)},
          {"point_sets", list_json(run.point_sets, point_set_json)},
          {"shapes", list_json(run.shapes, shapes_json)},
          {"metrics", metrics_json(run.metrics)},
          {"series", list_json(run.series, series_json)},
          {"events", list_json(run.events, report_event_json)},
          {"images", list_json(run.images, image_json)},
          {"notes", run.notes}};
}

nlohmann::json report_event_json(const ReportEvent& event) {
  return {{"kind", event.kind},
          {"t", rounded(event.timestamp_s, 6)},
          {"pose", pose_json(event.pose)},
          {"matched", pose_json(event.matched_pose)},
          {"label", event.label},
          {"weight", event.weight ? nlohmann::json(rounded(*event.weight, 4)) : nullptr},
          {"accepted", event.accepted}};
}

}  // namespace laserslam

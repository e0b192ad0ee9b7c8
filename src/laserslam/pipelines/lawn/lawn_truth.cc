#include "laserslam/pipelines/lawn/lawn_truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "laserslam/common/error.h"
#include "laserslam/io/yaml_file.h"

namespace laserslam {
namespace {

std::vector<double> numbers(const YAML::Node& node, std::size_t count, const std::string& file,
                            const std::string& key) {
  if (!node || !node.IsSequence() || node.size() != count) {
    throw InputError(file, 0, key, "needs a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  try {
    for (const auto& value : node) values.push_back(value.as<double>());
  } catch (const YAML::Exception&) {
    throw InputError(file, 0, key, "needs a list of " + std::to_string(count) + " numbers");
  }
  return values;
}

double number(const YAML::Node& node, const std::string& file, const std::string& key) {
  try {
    if (node) return node.as<double>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(file, 0, key, "needs a number");
}

}  // namespace

namespace {

LawnScenarioInfo parse_lawn_scenario(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_file(path);
  const std::string file = path.string();
  LawnScenarioInfo info;
  info.file = path;
  if (const YAML::Node origin = root["sensors"]["gps"]["origin_lat_lon_alt"]) {
    const auto v = numbers(origin, 3, file, "sensors.gps.origin_lat_lon_alt");
    info.datum = GeodeticPoint{v[0], v[1], v[2]};
  }
  const YAML::Node dims = root["dimensions"];
  const auto object = [&](const char* key, const char* size_key, const std::string& name,
                          LawnLayer layer) {
    const YAML::Node node = dims[key];
    if (!node) return;
    const std::string prefix = std::string("dimensions.") + key + ".";
    const auto size = numbers(node[size_key], 2, file, prefix + size_key);
    const auto center = numbers(node["center_m"], 2, file, prefix + "center_m");
    info.objects.push_back({name,
                            layer,
                            {center[0], center[1]},
                            size[0],
                            size[1],
                            number(node["yaw_deg"], file, prefix + "yaw_deg")});
  };
  if (dims) {
    object("table", "top_size_m", "table", LawnLayer::kObstacle);
    object("flower_bed", "size_m", "flower_bed", LawnLayer::kLowObject);
  }
  return info;
}

}  // namespace

std::optional<LawnScenarioInfo> read_lawn_scenario(const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / "scenario.yaml";
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    return parse_lawn_scenario(path);
  } catch (const YAML::Exception& error) {
    // A key looked up in a value that is not a map ("sensors: 5" has no "gps").
    throw InputError(path.string(), error.mark.line >= 0 ? error.mark.line + 1 : 0, "", error.msg);
  }
}

const LawnObject* nearest_object(const std::vector<LawnObject>& objects, LawnLayer layer,
                                 const Eigen::Vector2d& center_m, double radius_m) {
  const LawnObject* best = nullptr;
  double best_distance = radius_m;
  for (const auto& object : objects) {
    if (object.layer != layer) continue;
    const double d = (object.fitted.rectangle.center_m - center_m).norm();
    if (d < best_distance) {
      best_distance = d;
      best = &object;
    }
  }
  return best;
}

void add_truth_metrics(Metrics& metrics, const std::vector<LawnObject>& objects,
                       const std::vector<LawnTruthObject>& truth, double match_radius_m) {
  for (const auto& t : truth) {
    const LawnObject* best = nearest_object(objects, t.layer, t.center_m, match_radius_m);
    const std::string key = "truth_" + t.name;
    metrics.set(key + "_found", best != nullptr);
    if (best == nullptr) continue;
    const auto& r = best->fitted.rectangle;
    metrics.set(key + "_length_m", r.length_m);
    metrics.set(key + "_width_m", r.width_m);
    metrics.set(key + "_length_error_mm", 1000.0 * (r.length_m - t.length_m));
    metrics.set(key + "_width_error_mm", 1000.0 * (r.width_m - t.width_m));
    metrics.set(key + "_center_error_mm", 1000.0 * (r.center_m - t.center_m).norm());
  }
}

StationPoseError station_pose_error(const std::vector<Eigen::Vector2d>& estimated,
                                    const std::vector<Eigen::Vector2d>& truth) {
  if (estimated.size() != truth.size()) {
    throw std::invalid_argument("station_pose_error: " + std::to_string(estimated.size()) +
                                " estimates for " + std::to_string(truth.size()) + " stations");
  }
  StationPoseError error;
  if (estimated.empty()) return error;
  for (std::size_t i = 0; i < truth.size(); ++i) error.common_offset_m += estimated[i] - truth[i];
  error.common_offset_m /= static_cast<double>(truth.size());
  double squares = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double e = (estimated[i] - truth[i] - error.common_offset_m).norm();
    squares += e * e;
    error.worst_m = std::max(error.worst_m, e);
  }
  error.rms_m = std::sqrt(squares / static_cast<double>(truth.size()));
  return error;
}

}  // namespace laserslam

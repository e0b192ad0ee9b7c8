#include "laserslam/io/map_yaml.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/yaml_file.h"

namespace laserslam {
namespace {

template <typename T>
T required(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node node = root[key];
  if (!node) throw InputError(file, 0, key, "missing key");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file, static_cast<std::size_t>(node.Mark().line + 1), key, "malformed value");
  }
}

}  // namespace

void write_map_yaml(const std::filesystem::path& path, const MapYaml& map) {
  // Written by hand rather than with YAML::Emitter so that numbers get their shortest exact form
  // (0.05, not 0.050000000000000003), as map_server users expect to read them.
  std::ostringstream out;
  out << "image: " << map.image << "\n"
      << "mode: " << map.mode << "\n"
      << "resolution: " << format_number(map.resolution_m) << "\n"
      << "origin: [" << format_number(map.origin_x_m) << ", " << format_number(map.origin_y_m)
      << ", " << format_number(map.origin_yaw_rad) << "]\n"
      << "negate: " << map.negate << "\n"
      << "occupied_thresh: " << format_number(map.occupied_thresh) << "\n"
      << "free_thresh: " << format_number(map.free_thresh) << "\n";
  write_file_atomically(path, out.str());
}

MapYaml read_map_yaml(const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root = load_yaml_file(file);
  if (!root.IsMap()) throw InputError(file, 0, "", "not a YAML map");
  MapYaml map;
  map.image = required<std::string>(root, "image", file);
  map.resolution_m = required<double>(root, "resolution", file);
  if (!(map.resolution_m > 0.0)) throw InputError(file, 0, "resolution", "must be > 0");
  const auto origin = required<std::vector<double>>(root, "origin", file);
  if (origin.size() != 3) throw InputError(file, 0, "origin", "expected [x, y, yaw]");
  map.origin_x_m = origin[0];
  map.origin_y_m = origin[1];
  map.origin_yaw_rad = origin[2];
  map.negate = required<int>(root, "negate", file);
  map.occupied_thresh = required<double>(root, "occupied_thresh", file);
  map.free_thresh = required<double>(root, "free_thresh", file);
  if (root["mode"]) map.mode = required<std::string>(root, "mode", file);
  return map;
}

}  // namespace laserslam

#include "laserslam/sim/world_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <set>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/yaml_file.h"

namespace laserslam {
namespace {

std::size_t line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? static_cast<std::size_t>(node.Mark().line + 1) : 0;
}

// Reads one YAML map node, checking its keys; every error names the file, line and key.
class NodeReader {
 public:
  NodeReader(const YAML::Node& node, std::string file, std::string prefix,
             std::set<std::string> allowed)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!node_.IsMap()) fail(node_, "", "expected a map");
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) fail(entry.first, "", "a key must be a word");
      const auto key = entry.first.Scalar();
      if (allowed.count(key) == 0) fail(entry.first, key, "unknown key");
    }
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const {
    const std::string full = prefix_.empty() ? key : (key.empty() ? prefix_ : prefix_ + "." + key);
    throw InputError(file_, line_of(at), full.empty() ? "(root)" : full, message);
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node child(const std::string& key) const { return node_[key]; }

  std::string text(const std::string& key, const std::string& fallback) const {
    const YAML::Node value = node_[key];
    if (!value) return fallback;
    if (!value.IsScalar()) fail(value, key, "expected a string");
    return value.Scalar();
  }

  double number(const std::string& key) const {
    const YAML::Node value = node_[key];
    if (!value) fail(node_, key, "missing");
    return number_of(value, key);
  }

  double number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }

  double number_of(const YAML::Node& value, const std::string& key) const {
    double result = 0.0;
    try {
      if (!value.IsScalar()) throw YAML::Exception(value.Mark(), "not a scalar");
      result = value.as<double>();
    } catch (const YAML::Exception&) {
      fail(value, key, "expected a number");
    }
    if (!std::isfinite(result)) fail(value, key, "must be finite");
    return result;
  }

  Eigen::Vector2d point(const YAML::Node& value, const std::string& key) const {
    if (!value.IsSequence() || value.size() != 2) fail(value, key, "expected [x, y]");
    return {number_of(value[0], key), number_of(value[1], key)};
  }

  Eigen::Vector2d point(const std::string& key) const {
    const YAML::Node value = node_[key];
    if (!value) fail(node_, key, "missing");
    return point(value, key);
  }

  bool flag(const std::string& key, bool fallback) const {
    const YAML::Node value = node_[key];
    if (!value) return fallback;
    try {
      return value.as<bool>();
    } catch (const YAML::Exception&) {
      fail(value, key, "expected true or false");
    }
  }

  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
};

void check_heights(const NodeReader& reader, double base, double top) {
  if (base < 0.0) {
    reader.fail(reader.child("base_m"), "base_m", "must be >= 0, got " + format_number(base));
  }
  if (!(top > base)) {
    reader.fail(reader.child("top_m"), "top_m",
                "must be above base_m (" + format_number(base) + "), got " + format_number(top));
  }
}

void read_object(const YAML::Node& node, const std::string& file, std::size_t index, World& world) {
  const std::string prefix = "objects[" + std::to_string(index) + "]";
  NodeReader probe(
      node, file, prefix,
      {"name", "type", "footprint", "center", "size", "yaw_deg", "radius_m", "base_m", "top_m"});
  const std::string type = probe.text("type", "");
  const std::string name = probe.text("name", type + "_" + std::to_string(index));
  const double base = probe.number_or("base_m", 0.0);
  const double top = probe.number("top_m");
  check_heights(probe, base, top);
  if (type == "prism") {
    NodeReader reader(node, file, prefix, {"name", "type", "footprint", "base_m", "top_m"});
    const YAML::Node footprint = reader.child("footprint");
    if (!footprint) reader.fail(node, "footprint", "missing");
    if (!footprint.IsSequence()) reader.fail(footprint, "footprint", "expected a list of [x, y]");
    Prism prism{name, {}, base, top};
    for (const auto& vertex : footprint)
      prism.footprint.push_back(reader.point(vertex, "footprint"));
    if (const auto problem = footprint_problem(prism.footprint))
      reader.fail(footprint, "footprint", *problem);
    world.prisms.push_back(std::move(prism));
  } else if (type == "box") {
    NodeReader reader(node, file, prefix,
                      {"name", "type", "center", "size", "yaw_deg", "base_m", "top_m"});
    const Eigen::Vector2d center = reader.point("center");
    const Eigen::Vector2d size = reader.point("size");
    if (!(size.x() > 0.0 && size.y() > 0.0))
      reader.fail(reader.child("size"), "size", "must be > 0");
    world.prisms.push_back(
        {name,
         box_footprint(center, size.x(), size.y(), deg_to_rad(reader.number_or("yaw_deg", 0.0))),
         base, top});
  } else if (type == "cylinder") {
    NodeReader reader(node, file, prefix,
                      {"name", "type", "center", "radius_m", "base_m", "top_m"});
    const double radius = reader.number("radius_m");
    if (!(radius > 0.0))
      reader.fail(reader.child("radius_m"), "radius_m",
                  "must be > 0, got " + format_number(radius));
    world.cylinders.push_back({name, reader.point("center"), radius, base, top});
  } else {
    probe.fail(probe.has("type") ? probe.child("type") : node, "type",
               "expected prism, box or cylinder, got '" + type + "'");
  }
}

}  // namespace

World load_world_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root = load_yaml_file(file);
  if (root.IsNull()) throw InputError(file, 0, "", "empty world file");
  const NodeReader reader(root, file, "",
                          {"name", "floor", "ceiling_height_m", "occupancy_map", "objects"});
  World world;
  if (reader.has("occupancy_map")) {
    const NodeReader map(reader.child("occupancy_map"), file, "occupancy_map",
                         {"yaml", "wall_height_m", "base_m"});
    const std::string yaml = map.text("yaml", "");
    if (yaml.empty()) map.fail(map.node(), "yaml", "missing");
    const double base = map.number_or("base_m", 0.0);
    const double top = map.number("wall_height_m");
    if (base < 0.0) map.fail(map.child("base_m"), "base_m", "must be >= 0");
    if (!(top > base))
      map.fail(map.child("wall_height_m"), "wall_height_m", "must be above base_m");
    world = world_from_occupancy_map(path.parent_path() / yaml, top, base);
  }
  world.name = reader.text("name", path.stem().string());
  world.has_floor = reader.flag("floor", true);
  if (reader.has("ceiling_height_m")) {
    const double ceiling = reader.number("ceiling_height_m");
    if (!(ceiling > 0.0)) {
      reader.fail(reader.child("ceiling_height_m"), "ceiling_height_m",
                  "must be > 0, got " + format_number(ceiling));
    }
    world.ceiling_height_m = ceiling;
  }
  if (reader.has("objects")) {
    const YAML::Node objects = reader.child("objects");
    if (!objects.IsSequence()) reader.fail(objects, "objects", "expected a list of objects");
    for (std::size_t i = 0; i < objects.size(); ++i) read_object(objects[i], file, i, world);
  }
  if (world.object_count() == 0) throw InputError(file, 0, "objects", "the world has no objects");
  return world;
}

void write_world_file(const std::filesystem::path& path, const World& world) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << world.name;
  out << YAML::Key << "floor" << YAML::Value << world.has_floor;
  if (world.ceiling_height_m) {
    out << YAML::Key << "ceiling_height_m" << YAML::Value << format_number(*world.ceiling_height_m);
  }
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  const auto number = [](double v) { return format_number(v); };
  for (const auto& prism : world.prisms) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << prism.name << YAML::Key << "type" << YAML::Value
        << "prism";
    out << YAML::Key << "footprint" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : prism.footprint)
      out << YAML::BeginSeq << number(p.x()) << number(p.y()) << YAML::EndSeq;
    out << YAML::EndSeq;
    out << YAML::Key << "base_m" << YAML::Value << number(prism.base_m) << YAML::Key << "top_m"
        << YAML::Value << number(prism.top_m) << YAML::EndMap;
  }
  for (const auto& c : world.cylinders) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "type" << YAML::Value
        << "cylinder";
    out << YAML::Key << "center" << YAML::Value << YAML::BeginSeq << number(c.center.x())
        << number(c.center.y()) << YAML::EndSeq;
    out << YAML::Key << "radius_m" << YAML::Value << number(c.radius_m) << YAML::Key << "base_m"
        << YAML::Value << number(c.base_m) << YAML::Key << "top_m" << YAML::Value << number(c.top_m)
        << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  write_file_atomically(path,
                        "# laserslam world (docs/sim.md)\n" + std::string(out.c_str()) + "\n");
}

World world_from_occupancy_map(const std::filesystem::path& map_yaml, double top_m, double base_m) {
  const MapYaml map = read_map_yaml(map_yaml);
  if (map.origin_yaw_rad != 0.0) {
    throw InputError(map_yaml.string(), 0, "origin",
                     "maps with a rotated origin are not supported");
  }
  const std::filesystem::path image_path = map_yaml.parent_path() / map.image;
  const GrayImage image = read_pgm(image_path);
  World world;
  world.name = map_yaml.stem().string();
  const auto occupied = [&](int x, int y) {
    const double value = image.at(x, y) / 255.0;
    const double p = map.negate != 0 ? value : 1.0 - value;
    return p > map.occupied_thresh;
  };
  // Greedy rectangle cover: take the run starting at the first unused occupied pixel and grow
  // it downwards while the rows below hold the same run.
  std::vector<std::uint8_t> used(
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), 0);
  const auto at = [&](int x, int y) -> std::uint8_t& {
    return used[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                static_cast<std::size_t>(x)];
  };
  const double r = map.resolution_m;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (at(x, y) != 0 || !occupied(x, y)) continue;
      int x1 = x;
      while (x1 + 1 < image.width && at(x1 + 1, y) == 0 && occupied(x1 + 1, y)) ++x1;
      int y1 = y;
      const auto row_free = [&](int row) {
        for (int k = x; k <= x1; ++k) {
          if (at(k, row) != 0 || !occupied(k, row)) return false;
        }
        return true;
      };
      while (y1 + 1 < image.height && row_free(y1 + 1)) ++y1;
      for (int row = y; row <= y1; ++row) {
        for (int k = x; k <= x1; ++k) at(k, row) = 1;
      }
      // Row 0 is the top of the image; the origin is the lower-left corner of the map.
      const Eigen::Vector2d lo(map.origin_x_m + x * r,
                               map.origin_y_m + (image.height - 1 - y1) * r);
      const Eigen::Vector2d hi(map.origin_x_m + (x1 + 1) * r,
                               map.origin_y_m + (image.height - y) * r);
      world.prisms.push_back({"cells_" + std::to_string(world.prisms.size()),
                              rectangle_footprint(lo, hi), base_m, top_m});
    }
  }
  if (world.prisms.empty())
    throw InputError(image_path.string(), 0, "", "the map has no occupied pixels");
  return world;
}

}  // namespace laserslam

#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace laserslam {

// Parses a YAML file. A missing file or a syntax error becomes an InputError naming the file
// (and the line, for syntax errors), so every YAML reader reports them the same way.
YAML::Node load_yaml_file(const std::filesystem::path& path);

}  // namespace laserslam

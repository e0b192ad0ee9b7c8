#include "laserslam/io/yaml_file.h"

#include "laserslam/common/error.h"

namespace laserslam {

YAML::Node load_yaml_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, 0, "", "no such file");
  } catch (const YAML::ParserException& error) {
    throw InputError(file, static_cast<std::size_t>(error.mark.line + 1), "YAML", error.msg);
  }
}

}  // namespace laserslam

#include "laserslam/io/rosbag2_metadata.h"

#include <yaml-cpp/yaml.h>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

// node[key] where node is a map; otherwise (absent, a scalar or a list, where yaml-cpp's operator[]
// throws: libFuzzer's finding) no node.
YAML::Node child(const YAML::Node& node, const char* key) {
  return node.IsDefined() && node.IsMap() ? node[key] : YAML::Node(YAML::NodeType::Undefined);
}

template <typename T>
T scalar(const YAML::Node& node, const std::string& name, const std::string& field) {
  if (!node.IsDefined()) throw InputError(name, 0, field, "missing");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(name, node.Mark().line + 1, field, "not a valid value");
  }
}

}  // namespace

Rosbag2Metadata parse_rosbag2_metadata(const std::string& name, std::string_view text) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    throw InputError(name, error.mark.line + 1, "", "not YAML: " + error.msg);
  }
  const YAML::Node info = child(root, "rosbag2_bagfile_information");
  if (!info || !info.IsMap()) {
    throw InputError(name, 0, "rosbag2_bagfile_information",
                     "missing (not a rosbag2 metadata.yaml)");
  }
  Rosbag2Metadata metadata;
  auto field = [&](const char* key) { return child(info, key); };
  if (field("version")) metadata.version = scalar<int>(field("version"), name, "version");
  if (field("storage_identifier"))
    metadata.storage_identifier =
        scalar<std::string>(field("storage_identifier"), name, "storage_identifier");
  if (const YAML::Node start = child(field("starting_time"), "nanoseconds_since_epoch")) {
    metadata.starting_time_ns = scalar<std::uint64_t>(start, name, "starting_time");
  }
  if (const YAML::Node duration = child(field("duration"), "nanoseconds")) {
    metadata.duration_ns = scalar<std::uint64_t>(duration, name, "duration");
  }
  if (field("message_count"))
    metadata.message_count = scalar<std::uint64_t>(field("message_count"), name, "message_count");
  if (field("compression_format"))
    metadata.compression_format =
        scalar<std::string>(field("compression_format"), name, "compression_format");
  if (field("compression_mode"))
    metadata.compression_mode =
        scalar<std::string>(field("compression_mode"), name, "compression_mode");
  const YAML::Node files = field("relative_file_paths");
  if (!files || !files.IsSequence() || files.size() == 0) {
    throw InputError(name, 0, "relative_file_paths", "missing or empty (the bag names no files)");
  }
  for (const auto& file : files)
    metadata.relative_file_paths.push_back(scalar<std::string>(file, name, "relative_file_paths"));
  const YAML::Node topics = field("topics_with_message_count");
  if (topics && topics.IsSequence()) {
    for (const auto& entry : topics) {
      const YAML::Node topic = child(entry, "topic_metadata");
      if (!topic || !topic.IsMap())
        throw InputError(name, entry.Mark().line + 1, "topic_metadata", "missing");
      Rosbag2Metadata::Topic t;
      t.name = scalar<std::string>(topic["name"], name, "topic_metadata.name");
      t.type = scalar<std::string>(topic["type"], name, "topic_metadata.type");
      if (topic["serialization_format"])
        t.serialization_format =
            scalar<std::string>(topic["serialization_format"], name, "serialization_format");
      if (entry["message_count"])
        t.message_count = scalar<std::uint64_t>(entry["message_count"], name, "message_count");
      metadata.topics.push_back(std::move(t));
    }
  }
  return metadata;
}

}  // namespace laserslam

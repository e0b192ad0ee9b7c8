#include "laserslam/pipelines/logs/log_conversion.h"

#include <yaml-cpp/yaml.h>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/ros2_log_writer.h"

namespace laserslam {
namespace {

LogConversionResult write_mcap(MeasurementSource& source, AtomicFile& file,
                               const ProgressCallback& progress, mcap::Statistics* statistics,
                               std::map<std::string, std::string>* types) {
  mcap::Writer writer(file.stream());
  Ros2LogWriter log(writer);
  std::size_t done = 0;
  while (auto measurement = source.next()) {
    log.write(*measurement);
    if (progress && ++done % 1000 == 0) progress({done, 0, source.fraction_consumed()});
  }
  writer.finish();
  LogConversionResult result;
  result.skipped = log.skipped();
  result.chunks = writer.statistics().chunk_count;
  for (const auto& channel : writer.channels()) {
    const auto count = writer.statistics().channel_message_counts.find(channel.id);
    result.messages[channel.topic] =
        count == writer.statistics().channel_message_counts.end() ? 0 : count->second;
    if (types != nullptr) (*types)[channel.topic] = writer.schemas().at(channel.schema_id - 1).name;
  }
  if (statistics != nullptr) *statistics = writer.statistics();
  return result;
}

std::string metadata_yaml(const std::string& file, const mcap::Statistics& statistics,
                          const LogConversionResult& result,
                          const std::map<std::string, std::string>& types) {
  YAML::Emitter out;
  const std::uint64_t duration = statistics.message_end_time - statistics.message_start_time;
  out << YAML::BeginMap << YAML::Key << "rosbag2_bagfile_information" << YAML::Value
      << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << 5;
  out << YAML::Key << "storage_identifier" << YAML::Value << "mcap";
  out << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds"
      << YAML::Value << duration << YAML::EndMap;
  out << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key
      << "nanoseconds_since_epoch" << YAML::Value << statistics.message_start_time << YAML::EndMap;
  out << YAML::Key << "message_count" << YAML::Value << statistics.message_count;
  out << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const auto& [topic, count] : result.messages) {
    out << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << topic;
    out << YAML::Key << "type" << YAML::Value << types.at(topic);
    out << YAML::Key << "serialization_format" << YAML::Value << "cdr";
    out << YAML::Key << "offered_qos_profiles" << YAML::Value << "";
    out << YAML::EndMap << YAML::Key << "message_count" << YAML::Value << count << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "compression_format" << YAML::Value << "";
  out << YAML::Key << "compression_mode" << YAML::Value << "";
  out << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq << file
      << YAML::EndSeq;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

LogConversionResult convert_log_to_mcap(MeasurementSource& source, const std::filesystem::path& out,
                                        const ProgressCallback& progress) {
  AtomicFile file(out);
  LogConversionResult result = write_mcap(source, file, progress, nullptr, nullptr);
  file.commit();
  return result;
}

LogConversionResult convert_log_to_rosbag2(MeasurementSource& source,
                                           const std::filesystem::path& folder,
                                           const ProgressCallback& progress) {
  const OutputDirectory directory(folder);
  const std::string name = folder.filename().empty() ? folder.parent_path().filename().string()
                                                     : folder.filename().string();
  const std::string file_name = name + "_0.mcap";
  AtomicFile file(folder / file_name);
  mcap::Statistics statistics;
  std::map<std::string, std::string> types;
  LogConversionResult result = write_mcap(source, file, progress, &statistics, &types);
  const std::string yaml = metadata_yaml(file_name, statistics, result, types);
  file.commit();
  write_file_atomically(folder / "metadata.yaml", yaml);
  return result;
}

}  // namespace laserslam

// mcap_read_runner [LOG...]: reading throughput of MCAP (zstd chunks). Each log (default: the raw
// CSAIL, ACES and Intel logs of ../shared/datasets) is converted to a ROS 2 MCAP file in a temp
// folder (laserslam convert's writer), then read three ways: the records and messages alone
// (mcap::MessageReader: decompression, CRC, record parsing), the messages decoded by their
// schemas (decode_cdr), and the whole measurement source (Ros2BagReader). Prints CPU seconds and
// MB/s of decompressed chunk data per CPU second (the wall clock counts other work on a shared
// machine), and the same log read as CARMEN for comparison.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "laserslam/io/cdr_message.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/mapped_file.h"
#include "laserslam/io/mcap_file.h"
#include "laserslam/io/ros2_bag_reader.h"
#include "laserslam/pipelines/logs/log_conversion.h"

namespace {

double cpu_now() { return static_cast<double>(std::clock()) / static_cast<double>(CLOCKS_PER_SEC); }

struct Reading {
  double cpu_s = 0.0;
  std::size_t items = 0;
};

template <typename Read>
Reading timed(Read read) {
  const double start = cpu_now();
  const std::size_t items = read();
  return {cpu_now() - start, items};
}

void bench(const std::filesystem::path& log, const std::filesystem::path& dir) {
  using namespace laserslam;
  const std::filesystem::path mcap_path = dir / (log.stem().string() + ".mcap");
  {
    auto source = open_log(log.string());
    convert_log_to_mcap(*source, mcap_path);
  }
  const MappedFile mapped(mcap_path.string());
  const mcap::McapFile file(mcap_path.string(), mapped.bytes());
  double uncompressed_mb = 0.0;
  for (const auto& index : file.chunk_indexes()) uncompressed_mb += 1e-6 * index.uncompressed_size;
  const Reading records = timed([&] {
    mcap::MessageReader reader(file);
    std::size_t messages = 0;
    while (reader.next()) ++messages;
    return messages;
  });
  const Reading decoded = timed([&] {
    mcap::MessageReader reader(file);
    std::map<std::uint16_t, std::unique_ptr<MsgSchema>> schemas;
    std::size_t messages = 0;
    while (const auto message = reader.next()) {
      auto& schema = schemas[message->channel_id];
      if (!schema) {
        const mcap::Schema* s = reader.schema(reader.channel(message->channel_id)->schema_id);
        schema = std::make_unique<MsgSchema>(s->name, s->data);
      }
      messages += decode_cdr(*schema, message->data).items().empty() ? 0 : 1;
    }
    return messages;
  });
  const Reading measurements = timed([&] {
    Ros2BagReader reader(mcap_path);
    std::size_t count = 0;
    while (reader.next()) ++count;
    return count;
  });
  const Reading carmen = timed([&] {
    auto source = open_log(log.string());
    std::size_t count = 0;
    while (source->next()) ++count;
    return count;
  });
  std::printf("%-22s %8.2f %8.2f %8zu %8.3f %8.0f %8.3f %8.3f %8.3f\n", log.filename().c_str(),
              1e-6 * static_cast<double>(mapped.bytes().size()), uncompressed_mb, records.items,
              records.cpu_s, uncompressed_mb / records.cpu_s, decoded.cpu_s, measurements.cpu_s,
              carmen.cpu_s);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> logs;
  for (int i = 1; i < argc; ++i) logs.emplace_back(argv[i]);
  if (logs.empty()) {
    const std::filesystem::path datasets = LASERSLAM_DATASETS_DIR;
    for (const char* name :
         {"csail/mit-csail.clf.gz", "aces/aces.raw.clf.gz", "intel/intel.raw.clf.gz"})
      if (std::filesystem::exists(datasets / name)) logs.push_back(datasets / name);
  }
  if (logs.empty()) {
    std::fprintf(stderr, "mcap_read_runner: no logs given and none in %s\n",
                 LASERSLAM_DATASETS_DIR);
    return 1;
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mcap_read_runner_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::printf("%-22s %8s %8s %8s %8s %8s %8s %8s %8s\n", "log", "file_MB", "chunk_MB", "messages",
              "read_s", "MB/s", "decode_s", "source_s", "carmen_s");
  for (const auto& log : logs) {
    try {
      bench(log, dir);
    } catch (const std::exception& error) {
      std::printf("%-22s error: %s\n", log.filename().c_str(), error.what());
    }
  }
  std::filesystem::remove_all(dir);
  std::printf("(cpu seconds; MB/s = decompressed chunk MB per CPU second of read_s)\n");
  return 0;
}

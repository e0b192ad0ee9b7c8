// The replay driver of a fuzz target, for builds without libFuzzer (gcc, the ASan+UBSan suite):
// runs the target's LLVMFuzzerTestOneInput over files, as libFuzzer runs a crash input.
//
//   fuzz_<target>_replay [--write-seeds DIR] [--datasets DIR] PATH...
//
// --write-seeds makes the target's seeds in DIR first (write_seeds, from ../shared/datasets when
// --datasets names it) and replays them too. PATHs are files or folders (every file below them);
// missing ones are skipped. Fails when no input was found at all, so a test of it cannot pass
// without running the target.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fuzz/support/fuzz_support.h"

namespace {

std::vector<std::filesystem::path> input_files(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) {
    files.push_back(path);
  } else if (std::filesystem::is_directory(path, error)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
      if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::size_t replay(const std::filesystem::path& path) {
  const auto files = input_files(path);
  for (const auto& file : files) {
    const std::string bytes = laserslam::fuzz::read_bytes(file);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz replay: %zu inputs from %s\n", files.size(), path.c_str());
  return files.size();
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::filesystem::path> seeds_dir;
  std::optional<std::filesystem::path> datasets;
  std::vector<std::filesystem::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if ((argument == "--write-seeds" || argument == "--datasets") && i + 1 < argc) {
      (argument == "--datasets" ? datasets : seeds_dir) = argv[++i];
    } else if (argument.rfind("--", 0) == 0) {
      std::fprintf(stderr, "usage: %s [--write-seeds DIR] [--datasets DIR] PATH...\n", argv[0]);
      return 2;
    } else {
      paths.emplace_back(argument);
    }
  }
  if (datasets && !std::filesystem::is_directory(*datasets)) {
    std::printf("fuzz replay: no datasets folder %s; seeds from the writers only\n",
                datasets->c_str());
    datasets.reset();
  }
  std::size_t inputs = 0;
  if (seeds_dir) {
    laserslam::fuzz::SeedWriter seeds(*seeds_dir, datasets);
    laserslam::fuzz::write_seeds(seeds);
    inputs += replay(*seeds_dir);
  }
  for (const auto& path : paths) inputs += replay(path);
  if (inputs == 0) {
    std::fprintf(stderr, "fuzz replay: no input found\n");
    return 1;
  }
  std::printf("fuzz replay: %zu inputs, no finding\n", inputs);
  return 0;
}

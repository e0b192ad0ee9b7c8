#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace laserslam::testing {

// The MCAP conformance files in ../shared are Git LFS pointers ("version
// https://git-lfs.github.com/spec/v1", "oid sha256:...", "size N") whose contents were not
// fetched; their .json files are whole. The reference generator
// (foxglove/mcap tests/conformance/scripts/generate-inputs.ts) lays each file out from the
// records its .json lists and the variant's features, so the file can be laid out again the same
// way: the data section from the .json's records (with the chunk, message indexes and padding the
// features ask for), then the summary, summary offsets and footer as the .json lists them. The
// caller checks the result against the pointer's SHA-256 and size before reading it, so a
// difference in the layout shows as a failed check, never as a passed conformance test.
std::string rebuild_conformance_file(const nlohmann::json& expected);

struct LfsPointer {
  std::string sha256;
  std::size_t size = 0;
};
// The pointer's oid and size, or nullopt when the file is not an LFS pointer.
std::optional<LfsPointer> read_lfs_pointer(const std::filesystem::path& path);

// SHA-256 (hex) of each file, by `sha256sum` (coreutils) in one run.
std::vector<std::string> sha256_of_files(const std::vector<std::filesystem::path>& paths);

}  // namespace laserslam::testing

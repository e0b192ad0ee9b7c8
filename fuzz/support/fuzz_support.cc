#include "fuzz/support/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <system_error>

#include "laserslam/io/line_reader.h"

namespace laserslam::fuzz {
namespace {

std::filesystem::path make_scratch_dir() {
  std::error_code error;
  std::filesystem::path base = "/dev/shm";
  if (!std::filesystem::is_directory(base, error) || access(base.c_str(), W_OK) != 0) {
    base = std::filesystem::temp_directory_path();
  }
  std::string pattern = (base / "laserslam-fuzz-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror("fuzz: mkdtemp");
    std::abort();
  }
  return pattern;
}

}  // namespace

const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path directory = make_scratch_dir();
  static const bool cleanup_registered = [] {
    return std::atexit([] {
             std::error_code error;
             std::filesystem::remove_all(scratch_dir(), error);
           }) == 0;
  }();
  (void)cleanup_registered;
  return directory;
}

std::filesystem::path write_input(std::string_view name, std::string_view data) {
  std::filesystem::path path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void remove_input(std::string_view name) {
  std::error_code error;
  std::filesystem::remove(scratch_dir() / name, error);
}

std::vector<std::string_view> split_files(std::string_view data, std::size_t count) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < count) {
    const auto at = data.find(kFileSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(data.substr(0, at));
    data.remove_prefix(at + kFileSeparator.size());
  }
  parts.push_back(data);
  return parts;
}

std::string join_files(const std::vector<std::string>& parts) {
  std::string joined;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) joined.append(kFileSeparator);
    joined.append(parts[i]);
  }
  return joined;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes;
  std::error_code error;
  bytes.resize(static_cast<std::size_t>(std::filesystem::file_size(path, error)));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

void check_error_message(const std::exception& error) {
  static const bool verbose = std::getenv("LASERSLAM_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", error.what());
  const std::string_view message = error.what();
  if (message.empty() || message.find('\n') != std::string_view::npos) {
    std::fprintf(stderr, "fuzz: the error message is not one line: [%s]\n", error.what());
    std::abort();
  }
}

SeedWriter::SeedWriter(std::filesystem::path directory,
                       std::optional<std::filesystem::path> datasets)
    : directory_(std::move(directory)), datasets_(std::move(datasets)) {
  std::filesystem::create_directories(directory_);
}

std::optional<std::filesystem::path> SeedWriter::dataset(const std::string& relative_path) const {
  if (!datasets_) return std::nullopt;
  std::error_code error;
  const std::filesystem::path path = *datasets_ / relative_path;
  if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
  return path;
}

void SeedWriter::add(const std::string& name, std::string_view bytes) {
  std::ofstream out(path(name), std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::size_t SeedWriter::count() const {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    if (entry.is_regular_file()) ++files;
  }
  return files;
}

std::filesystem::path source_dir() { return LASERSLAM_SOURCE_DIR; }

std::string sample_lines(const std::filesystem::path& path, std::size_t per_type,
                         std::size_t max_lines) {
  LineReader lines(path.string());
  std::map<std::string, std::size_t, std::less<>> taken;
  std::string text;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < 20000 && kept < max_lines; ++i) {
    const auto line = lines.next_line();
    if (!line) break;
    const std::string_view type = line->substr(0, line->find(' '));
    auto [entry, added] = taken.try_emplace(std::string(type), 0);
    if (entry->second++ < per_type) {
      text.append(*line).append("\n");
      ++kept;
    }
  }
  return text;
}

}  // namespace laserslam::fuzz

#pragma once

// What every fuzz target shares (docs/fuzzing.md): the parsers read files, so a target writes
// its input to a scratch file and hands the path over; inputs for parsers that read several
// files hold them one after another, split at kFileSeparator. A target also makes its own seed
// inputs (write_seeds) from the project's writers and from ../shared/datasets.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/common/error.h"

namespace laserslam::fuzz {

// Between the files of a multi-file input ("laser log, separator, GPS log, ...").
inline constexpr std::string_view kFileSeparator = "\n--8<--\n";

// A folder for this process's input files (under /dev/shm when there is one: no disk writes),
// created on first use and removed at exit.
const std::filesystem::path& scratch_dir();
// Writes `data` to scratch_dir() / name and returns that path.
std::filesystem::path write_input(std::string_view name, std::string_view data);
// Removes scratch_dir() / name (an input file some inputs do not have).
void remove_input(std::string_view name);
// `data` cut at kFileSeparator into at most `count` parts (the last keeps any further
// separators).
std::vector<std::string_view> split_files(std::string_view data, std::size_t count);
std::string join_files(const std::vector<std::string>& parts);
std::string read_bytes(const std::filesystem::path& path);

// The verdict on one parse: bad input must end in the project's InputError (ConfigError too for
// options, kOptions) with a one-line message (what the CLI prints). Anything else (another
// exception, a ConfigError from a data file, which names no file, a message with a line break, a
// crash) is a finding: this aborts, and libFuzzer saves the input. With LASERSLAM_FUZZ_VERBOSE
// set in the environment, every rejection is printed (to check seeds).
void check_error_message(const std::exception& error);
enum class Accept { kInputErrors, kOptions };
template <Accept kAccept = Accept::kInputErrors, typename Parse>
void parse_or_reject(Parse&& parse) {
  try {
    parse();
  } catch (const InputError& error) {
    check_error_message(error);
  } catch (const ConfigError& error) {
    if (kAccept != Accept::kOptions) throw;
    check_error_message(error);
  }
}

// The common case of a one-file parser: the input written to scratch_dir() / name, then
// parse(path) judged by parse_or_reject.
template <typename Parse>
void parse_input_file(std::string_view name, const std::uint8_t* data, std::size_t size,
                      Parse&& parse) {
  const std::filesystem::path path = write_input(name, {reinterpret_cast<const char*>(data), size});
  parse_or_reject([&] { parse(path); });
}

// Where a target's write_seeds puts its seeds.
class SeedWriter {
 public:
  SeedWriter(std::filesystem::path directory, std::optional<std::filesystem::path> datasets);
  // A file of ../shared/datasets, or nullopt when the folder or the file is absent.
  std::optional<std::filesystem::path> dataset(const std::string& relative_path) const;
  void add(const std::string& name, std::string_view bytes);
  // Where a writer of the project may write seed `name` itself.
  std::filesystem::path path(const std::string& name) const { return directory_ / name; }
  std::size_t count() const;

 private:
  std::filesystem::path directory_;
  std::optional<std::filesystem::path> datasets_;
};

// The project's source folder (for seeds made of its own files, e.g. configs/).
std::filesystem::path source_dir();

// A short sample of a text log (plain or gzip): its lines in file order, at most `per_type` of
// each type (first word) among the first 20000 lines, at most `max_lines` in all,
// '\n'-terminated. A log that starts with pages of ODOM still gives a seed with its scans.
std::string sample_lines(const std::filesystem::path& path, std::size_t per_type,
                         std::size_t max_lines = 60);

// Defined by each target, beside LLVMFuzzerTestOneInput.
void write_seeds(SeedWriter& seeds);

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

// Request paths of `laserslam view` (web/folder_files: resolve_in_folder): whatever the bytes,
// the answer is a file below the served folder or nothing. The folder holds a file, a run
// folder and a symbolic link to a file beside it, which must stay unreachable.
#include <cstdlib>
#include <fstream>

#include "fuzz/support/fuzz_support.h"
#include "laserslam/web/folder_files.h"

namespace laserslam::fuzz {
namespace {

struct ServedFolder {
  std::filesystem::path root;
  std::filesystem::path canonical_root;
};

const ServedFolder& served_folder() {
  static const ServedFolder folder = [] {
    const std::filesystem::path base = scratch_dir() / "request_path";
    std::filesystem::create_directories(base / "served" / "run1");
    std::ofstream(base / "secret.txt") << "secret";
    std::ofstream(base / "served" / "run1" / "report.html") << "<html></html>";
    std::error_code error;
    std::filesystem::create_symlink(base / "secret.txt", base / "served" / "run1" / "link.txt",
                                    error);
    return ServedFolder{base / "served", std::filesystem::canonical(base / "served")};
  }();
  return folder;
}

bool within(const std::filesystem::path& root, const std::filesystem::path& path) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  for (const char* path : {"/run1/report.html", "/run1/", "/", "/run1/../../secret.txt",
                           "/run1/link.txt", "//etc/passwd", "/./run1/./report.html"}) {
    std::string name = path;
    for (char& c : name) {
      if (c == '/' || c == '.') c = '_';
    }
    seeds.add("path" + name, path);
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using laserslam::fuzz::served_folder;
  const std::string request(reinterpret_cast<const char*>(data), size);
  const auto target = laserslam::resolve_in_folder(served_folder().root, request);
  // A finding: a path that resolves outside the folder (through "..", a link or otherwise).
  if (target && !laserslam::fuzz::within(served_folder().canonical_root, *target)) std::abort();
  return 0;
}

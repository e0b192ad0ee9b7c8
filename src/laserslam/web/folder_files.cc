#include "laserslam/web/folder_files.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

bool is_within(const std::filesystem::path& root, const std::filesystem::path& path) {
  auto r = root.begin();
  auto p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

std::optional<std::filesystem::path> resolve_in_folder(const std::filesystem::path& root,
                                                       const std::string& request_path) {
  if (request_path.empty() || request_path.front() != '/') return std::nullopt;
  if (request_path.find('\0') != std::string::npos) return std::nullopt;
  // Every part is a name inside the folder: no "..", no absolute path hidden after the first
  // slash ("//etc/passwd" is the parts "", "etc", "passwd" and stays inside).
  std::filesystem::path relative;
  std::stringstream parts(request_path.substr(1));
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (part == "..") return std::nullopt;
    if (part.empty() || part == ".") continue;
    relative /= part;
  }
  std::error_code error;
  const std::filesystem::path base = std::filesystem::canonical(root, error);
  if (error) return std::nullopt;
  const std::filesystem::path target = std::filesystem::weakly_canonical(base / relative, error);
  if (error || !is_within(base, target) || !std::filesystem::exists(target, error)) {
    return std::nullopt;
  }
  return target;
}

std::string content_type_for(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".json") return "application/json";
  if (extension == ".png") return "image/png";
  if (extension == ".csv") return "text/csv; charset=utf-8";
  if (extension == ".pgm") return "image/x-portable-graymap";
  for (const char* text : {".tum", ".log", ".txt", ".md", ".yaml", ".clf", ".relations"}) {
    if (extension == text) return "text/plain; charset=utf-8";
  }
  return "application/octet-stream";
}

std::string folder_index_html(const std::filesystem::path& root,
                              const std::filesystem::path& folder, int max_depth) {
  std::vector<std::string> reports;
  std::vector<std::string> entries;
  std::error_code error;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    if (it.depth() >= max_depth) it.disable_recursion_pending();
    const std::filesystem::path relative = std::filesystem::relative(it->path(), root, error);
    if (it->path().filename() == "report.html") reports.push_back(relative.generic_string());
    if (it.depth() == 0) {
      entries.push_back(relative.generic_string() + (it->is_directory() ? "/" : ""));
    }
  }
  std::sort(reports.begin(), reports.end());
  std::sort(entries.begin(), entries.end());
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>laserslam "
          "runs</title></head>\n<body style=\"font-family: sans-serif\">\n<h1>Reports</h1>\n<ul>\n";
  for (const std::string& report : reports) {
    page << "<li><a href=\"/" << html_escape(report) << "\">" << html_escape(report)
         << "</a></li>\n";
  }
  page << "</ul>\n<h2>Files</h2>\n<ul>\n";
  for (const std::string& entry : entries) {
    page << "<li><a href=\"/" << html_escape(entry) << "\">" << html_escape(entry) << "</a></li>\n";
  }
  page << "</ul>\n</body></html>\n";
  return page.str();
}

}  // namespace laserslam

#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace laserslam {

// The file (or folder) under `root` that an HTTP request path names (already %-decoded, as the
// server hands it over: "/run1/report.html"), or nullopt when the path has a ".." part, a NUL,
// or leads outside `root` by any other way (a symbolic link). `root` must exist.
std::optional<std::filesystem::path> resolve_in_folder(const std::filesystem::path& root,
                                                       const std::string& request_path);

// "text/html; charset=utf-8" for .html, "image/png", ...; text for the project's text outputs.
std::string content_type_for(const std::filesystem::path& file);

// The page `laserslam view` shows for a folder without report.html: links to every report.html
// below it (at most `max_depth` folders deep) and to its files.
std::string folder_index_html(const std::filesystem::path& root,
                              const std::filesystem::path& folder, int max_depth = 3);

}  // namespace laserslam

#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "laserslam/report/report_data.h"

namespace laserslam {

// The page: one self-contained HTML file (styles, script and data inline; no network), which
// shows every run of `runs` (report_json() objects). `live_events`: the page instead follows a
// running job's server-sent events at that URL (laserslam --serve).
std::string report_page(const std::string& title, const std::vector<nlohmann::json>& runs,
                        const std::string& live_events = "");

// Text for HTML: < > & " as entities.
std::string html_escape(const std::string& text);

// Writes `directory/report.html` (atomically) for one run.
void write_report_html(const std::filesystem::path& directory, const RunReport& run);

// The runs a report page holds (for `laserslam report DIR1 DIR2 ...`): objects, each with a
// string "title". Throws InputError naming the file when it is not a laserslam report.
std::vector<nlohmann::json> read_report_runs(const std::filesystem::path& html);

}  // namespace laserslam

#include "laserslam/report/report_html.h"

#include <fstream>
#include <sstream>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/report/report_assets.h"
#include "laserslam/report/report_json.h"

namespace laserslam {
namespace {

constexpr std::string_view kDataOpen = R"(<script type="application/json" id="laserslam-data">)";
constexpr std::string_view kScriptClose = "</script>";

// JSON inside <script> must not contain "</script" or "<!--": every '<' becomes \u003c, which
// is the same JSON.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string report_page(const std::string& title, const std::vector<nlohmann::json>& runs,
                        const std::string& live_events) {
  nlohmann::json data = {{"title", title}, {"runs", runs}};
  data["live"] = live_events.empty() ? nlohmann::json(nullptr) : nlohmann::json(live_events);
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>" << html_escape(title) << "</title>\n<style>\n"
       << kReportStyle << "</style>\n</head>\n<body>\n<div id=\"app\"></div>\n"
       << kDataOpen << script_safe(data.dump()) << kScriptClose << "\n<script>\n"
       << kReportScript << "</script>\n</body>\n</html>\n";
  return page.str();
}

void write_report_html(const std::filesystem::path& directory, const RunReport& run) {
  write_file_atomically(directory / "report.html", report_page(run.title, {report_json(run)}));
}

std::vector<nlohmann::json> read_report_runs(const std::filesystem::path& html) {
  std::ifstream in(html, std::ios::binary);
  if (!in) throw InputError(html.string(), 0, "", "no such file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t open = text.find(kDataOpen);
  const std::size_t begin = open == std::string::npos ? open : open + kDataOpen.size();
  const std::size_t end = open == std::string::npos ? open : text.find(kScriptClose, begin);
  if (end == std::string::npos) {
    throw InputError(html.string(), 0, "report", "not a laserslam report (no data block)");
  }
  std::vector<nlohmann::json> runs;
  try {
    const nlohmann::json data = nlohmann::json::parse(text.substr(begin, end - begin));
    runs = data.at("runs").get<std::vector<nlohmann::json>>();
  } catch (const nlohmann::json::exception& error) {
    throw InputError(html.string(), 0, "report data", error.what());
  }
  // `laserslam report` renames and regroups runs: each must be an object with a title.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].is_object() || !runs[i].contains("title") || !runs[i]["title"].is_string()) {
      throw InputError(html.string(), 0, "runs[" + std::to_string(i) + "]",
                       "not a run (an object with a title)");
    }
  }
  return runs;
}

}  // namespace laserslam

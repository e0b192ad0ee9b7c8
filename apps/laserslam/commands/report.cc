// laserslam report DIR1 DIR2 ... [--out FILE]: the runs' reports in one page, side by side or in
// one map view where they share a map frame.
#include <cstdio>
#include <filesystem>

#include "cli.h"
#include "commands.h"
#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/report/report_html.h"

namespace laserslam::cli {
namespace {

struct ReportArguments {
  std::vector<std::string> runs;
  std::string out = "report.html";
  std::string title;
  bool side_by_side = false;
  bool quiet = false;
};

void make_report(const ReportArguments& arguments) {
  std::vector<nlohmann::json> runs;
  for (const std::string& directory : arguments.runs) {
    const std::filesystem::path path(directory);
    const std::filesystem::path html =
        std::filesystem::is_directory(path) ? path / "report.html" : path;
    std::string name = (std::filesystem::is_directory(path) ? path : path.parent_path())
                           .lexically_normal()
                           .filename()
                           .string();
    if (name.empty() || name == ".") name = std::filesystem::absolute(path).filename().string();
    for (nlohmann::json run : read_report_runs(html)) {
      run["title"] = name + " (" + run.value("title", std::string("run")) + ")";
      if (arguments.side_by_side) run["frame"] = "";
      runs.push_back(std::move(run));
    }
  }
  const std::string title = arguments.title.empty()
                                ? "laserslam: " + std::to_string(runs.size()) + " runs"
                                : arguments.title;
  write_file_atomically(arguments.out, report_page(title, runs));
  if (!arguments.quiet) {
    std::printf("%zu runs in %s\n", runs.size(), arguments.out.c_str());
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto arguments = std::make_shared<ReportArguments>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Put runs side by side: their report.html pages in one (runs of the same log or simulated "
      "task share one map view)");
  command->add_option("runs", arguments->runs, "Run folders (or their report.html files)")
      ->required();
  command->add_option("--out", arguments->out, "The page to write (default: report.html)");
  command->add_option("--title", arguments->title, "Page title");
  command->add_flag("--side-by-side", arguments->side_by_side,
                    "One map view per run even where they share a map frame");
  command->add_flag("--quiet", arguments->quiet, "No summary line");
  command->callback([arguments] { make_report(*arguments); });
}

}  // namespace laserslam::cli

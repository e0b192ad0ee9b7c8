// The tables with one row per scenario: the environments and the rooms explored against the
// paper's published errors, and laserslam's defaults against the targets.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "laserslam/io/chart.h"
#include "laserslam/pipelines/helmet_experiment/headslam_report_parts.h"

namespace laserslam {
namespace headslam_report {
namespace {

struct ChartFile {
  std::string name;
  std::string caption;
};

// One row per scenario of `table`: the paper's published max error beside ours with the paper's
// settings and with laserslam's defaults (and their mean errors when `mean_columns`), recorded
// as <key_prefix><scenario>_{paper,laserslam}_max_marker_error and drawn as one bar chart.
// Returns the paper's-settings mean of the max error per scenario, for the findings.
std::map<std::string, double> scenarios_against_paper(const ExperimentTable& table,
                                                      const std::map<std::string, double>& paper,
                                                      const std::string& key_prefix,
                                                      bool mean_columns, const ChartFile& file,
                                                      const ChartOptions& options,
                                                      ReportPage& page) {
  std::vector<std::string> names;
  ChartSeries published{"paper", kPaperColor, {}, {}};
  ChartSeries ours_paper{"ours, paper's settings", kPaperSettingsColor, {}, {}};
  ChartSeries ours{"ours, laserslam's defaults", kLaserslamColor, {}, {}};
  std::map<std::string, double> paper_means;
  for (const std::string& scenario : unique_scenarios(table)) {
    const Stats p = page.results.stats(table, where(scenario, "paper"), max_marker_error);
    const Stats l = page.results.stats(table, where(scenario, "laserslam"), max_marker_error);
    const double published_value = paper.count(scenario) ? paper.at(scenario) : NAN;
    page.md << "| " << scenario << " | " << fixed(published_value, 1) << " | " << cell(p) << " | ";
    if (mean_columns) {
      page.md << cell(page.results.stats(table, where(scenario, "paper"), mean_marker_error))
              << " | ";
    }
    page.md << cell(l) << " |";
    if (mean_columns) {
      page.md << " "
              << cell(page.results.stats(table, where(scenario, "laserslam"), mean_marker_error))
              << " |";
    }
    page.md << "\n";
    names.push_back(scenario);
    published.y.push_back(published_value);
    ours_paper.y.push_back(p.mean());
    ours.y.push_back(l.mean());
    paper_means[scenario] = p.mean();
    page.record(key_prefix + key_part(scenario) + "_paper_max_marker_error", p);
    page.record(key_prefix + key_part(scenario) + "_laserslam_max_marker_error", l);
  }
  page.chart(file.name, bar_chart(names, {published, ours_paper, ours}, options), file.caption);
  return paper_means;
}

}  // namespace

void environment_table(const ExperimentTable& table, ReportPage& page) {
  const std::map<std::string, double> paper = {{"corridor-open", 12.0},
                                               {"corridor-closed", 18.0},
                                               {"corridor-obstacles", 6.0},
                                               {"room", 0.7}};
  page.md
      << "| scenario | paper: max error (m) | paper's settings: max error (m) | mean error (m) | "
         "laserslam's defaults: max error (m) | mean error (m) |\n|---|---|---|---|---|---|\n";
  ChartOptions o;
  o.title = "Ideal odometry: max marker error";
  o.y_label = "max error (m)";
  const std::map<std::string, double> mean_paper =
      scenarios_against_paper(table, paper, "environment_", true,
                              {"environment.png", "max marker error per environment"}, o, page);
  const auto value = [&](const std::string& s) {
    return mean_paper.count(s) ? mean_paper.at(s) : NAN;
  };
  const double open = value("corridor-open");
  const double closed = value("corridor-closed");
  const double obstacles = value("corridor-obstacles");
  const double room = value("room");
  if (!std::isfinite(open) || !std::isfinite(closed) || !std::isfinite(obstacles) ||
      !std::isfinite(room)) {
    return;  // a walk missing: the findings have nothing to be judged by
  }
  page.findings.push_back(
      {"Closed doors are worse than open doors (ideal odometry, paper's settings)", closed > open,
       "corridor-closed " + fixed(closed) + " m against corridor-open " + fixed(open) + " m",
       "with the doors shut the corridor offers even fewer features along its axis; when it "
       "still does not come out worse, the seeds' spread is larger than the difference"});
  page.findings.push_back(
      {"Obstacles help (ideal odometry, paper's settings)", obstacles < open,
       "corridor-obstacles " + fixed(obstacles) + " m against corridor-open " + fixed(open) + " m",
       "the movable walls and flip charts stand along the corridor sides, so at 4 m range they "
       "are in view only for a few metres each and the scans between them are as ambiguous as "
       "in the empty corridor"});
  page.findings.push_back(
      {"The room is far better than the corridor (at most a third of the best corridor's error)",
       room < std::min({open, closed, obstacles}) / 3.0,
       "room " + fixed(room) + " m against the corridors' " +
           fixed(std::min({open, closed, obstacles})) + " m at best",
       "the room's walls are all within the laser's range, so every scan constrains the pose "
       "in all directions"});
}

void rooms_table(const ExperimentTable& table, ReportPage& page) {
  const std::map<std::string, double> paper = {{"office-loop-6", 10.0}, {"office-loop-8", 6.0}};
  page.md << "| scenario | paper: max error (m) | paper's settings: max error (m) | laserslam's "
             "defaults: max error (m) |\n|---|---|---|---|\n";
  ChartOptions o;
  o.title = "Rooms explored: max marker error";
  o.y_label = "max error (m)";
  std::map<std::string, double> means = scenarios_against_paper(
      table, paper, "rooms_", false, {"rooms.png", "max marker error against the rooms explored"},
      o, page);
  if (means.count("office-loop-6") && means.count("office-loop-8")) {
    page.findings.push_back(
        {"More rooms explored, lower error (8 rooms better than 6, paper's settings)",
         means["office-loop-8"] < means["office-loop-6"],
         "8 rooms " + fixed(means["office-loop-8"]) + " m, 6 rooms " +
             fixed(means["office-loop-6"]) + " m",
         "the rooms break up the corridor's ambiguity only while the walker is inside or at the "
         "door; the error is made along the empty stretches of corridor between them, which "
         "are as long with 8 rooms as with 6 at the far end of the floor"});
  }
}

void targets_table(const ExperimentTable& table, ReportPage& page) {
  page.md << "| scenario | measure | target | worst seed | mean ± sd (min–max) | seeds | met |\n"
             "|---|---|---|---|---|---|---|\n";
  bool all = true;
  for (const std::string& scenario : unique_scenarios(table)) {
    const bool loop = scenario.rfind("office-loop", 0) == 0;
    const double target = loop                            ? 0.5
                          : scenario == "room"            ? 0.2
                          : scenario == "corridor-closed" ? 2.0
                                                          : 1.0;
    const Stats s = page.results.stats(table, where(scenario, "laserslam"),
                                       loop ? final_marker_error : max_marker_error);
    const bool met = s.failed == 0 && !s.values.empty() && s.max() <= target;
    all = all && met;
    page.md << "| " << scenario << " | " << (loop ? "final marker error" : "max marker error")
            << " | ≤ " << fixed(target, 1) << " m | " << fixed(s.max()) << " | " << cell(s) << " | "
            << s.values.size() << " | " << (met ? "yes" : "**no**") << " |\n";
    page.record("targets_" + key_part(scenario), s);
    page.metrics.set("targets_" + key_part(scenario) + "_met", met);
  }
  page.metrics.set("targets_met", all);
}

}  // namespace headslam_report
}  // namespace laserslam

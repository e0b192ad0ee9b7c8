// The loop-closure table: the error on the way out, at the far end and back at the start.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "laserslam/io/chart.h"
#include "laserslam/pipelines/helmet_experiment/headslam_report_parts.h"

namespace laserslam {
namespace headslam_report {
namespace {

// Way out / way back of a walk that passes each marker twice: first passes, in time order.
double max_first_pass_error(const ExperimentRunResult& r) {
  std::set<std::string> seen;
  double worst = 0.0;
  for (const auto& m : r.markers) {
    if (!seen.insert(m.id).second) continue;
    worst = std::max(worst, m.error_m);
  }
  return worst;
}

double turnaround_error(const ExperimentRunResult& r) {
  std::set<std::string> seen;
  double last = NAN;
  for (const auto& m : r.markers) {
    if (!seen.insert(m.id).second) break;
    last = m.error_m;
  }
  return last;
}

}  // namespace

void loop_table(const ExperimentTable& table, ReportPage& page) {
  page.md << "| scenario | settings | max error, way out (m) | error at the far end (m) | final "
             "error (m) | loops closed (final ≤ 0.5 m) |\n|---|---|---|---|---|---|\n";
  std::size_t paper_closed = 0;
  std::size_t paper_runs = 0;
  for (const std::string& scenario : unique_scenarios(table)) {
    for (const std::string settings : {"paper", "laserslam"}) {
      const Stats out = page.results.stats(table, where(scenario, settings), max_first_pass_error);
      const Stats far = page.results.stats(table, where(scenario, settings), turnaround_error);
      const Stats last = page.results.stats(table, where(scenario, settings), final_marker_error);
      std::size_t closed = 0;
      for (const double v : last.values) closed += v <= 0.5 ? 1 : 0;
      if (settings == "paper") {
        paper_closed += closed;
        paper_runs += last.runs;
      }
      page.md << "| " << scenario << " | " << settings_label(settings) << " | " << cell(out)
              << " | " << cell(far) << " | " << cell(last) << " | " << closed << " / " << last.runs
              << " |\n";
      page.record("loop_" + key_part(scenario) + "_" + settings + "_final_marker_error", last);
      page.metrics.set("loop_" + key_part(scenario) + "_" + settings + "_closed", closed);
    }
  }
  // Error per marker pass along the longest loop, first seed, both settings.
  const std::vector<std::string> loops = unique_scenarios(table);
  if (!loops.empty()) {
    std::vector<ChartSeries> series;
    for (const std::string settings : {"paper", "laserslam"}) {
      for (const auto& run : table.runs) {
        if (run.scenario != loops.back() || run.settings != settings || run.seed != 1) continue;
        const ExperimentRunResult* r = page.results.find(run);
        if (r == nullptr || !r->ok) continue;
        ChartSeries s{settings_label(settings),
                      settings == "paper" ? kPaperSettingsColor : kLaserslamColor,
                      {},
                      {}};
        for (std::size_t i = 0; i < r->markers.size(); ++i) {
          s.x.push_back(static_cast<double>(i + 1));
          s.y.push_back(r->markers[i].error_m);
        }
        series.push_back(s);
      }
    }
    ChartOptions o;
    o.title = loops.back() + ", seed 1: error at each marker pass";
    o.x_label = "marker pass (out along the corridor, then back)";
    o.y_label = "error (m)";
    page.chart("loop.png", line_chart(series, o), "error at each marker pass, out and back");
  }
  if (paper_runs == 0) return;  // nothing to judge the finding by
  page.findings.push_back(
      {"Loop closure fails with the paper's settings (final marker error above 0.5 m)",
       paper_closed < paper_runs,
       std::to_string(paper_runs - paper_closed) + " of " + std::to_string(paper_runs) +
           " runs end more than 0.5 m from the start marker",
       "the walk back retraces the corridor, so the map of the way out is seen again at every "
       "step: the filter stays registered to it instead of having to re-find it after a long "
       "excursion, and the start is reached with little error"});
}

}  // namespace headslam_report
}  // namespace laserslam

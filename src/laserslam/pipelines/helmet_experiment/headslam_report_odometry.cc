// The tables with one row per odometry variant: step odometry at fixed walking speeds, and
// noise on ideal odometry against head motion.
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

using SpeedMeans = std::map<std::string, std::map<std::string, double>>;  // scenario → speed → mean

// One line per scenario and settings over the fixed speeds; the paper's settings' means.
struct SpeedLines {
  std::vector<ChartSeries> series;
  SpeedMeans paper_means;
};

SpeedLines speed_lines(const ExperimentTable& table, const ReportPage& page,
                       const std::vector<std::string>& scenarios,
                       const std::vector<std::string>& variants) {
  SpeedLines lines;
  std::vector<ChartSeries>& series = lines.series;
  SpeedMeans& paper_means = lines.paper_means;
  const Rgb colors[] = {kPaperSettingsColor, {200, 60, 60}, kLaserslamColor, kExtraColor};
  int color = 0;
  for (const auto& settings : {"paper", "laserslam"}) {
    for (const auto& s : scenarios) {
      ChartSeries line{s + ", " + settings_label(settings), colors[color++ % 4], {}, {}};
      for (const auto& variant : variants) {
        if (variant == "settings") continue;
        const Stats st = page.results.stats(table, where(s, settings, variant), max_marker_error);
        line.x.push_back(std::stod(variant));
        line.y.push_back(st.mean());
        if (std::string(settings) == "paper") paper_means[s][variant] = st.mean();
      }
      series.push_back(line);
    }
  }
  return lines;
}

void speed_rows(const ExperimentTable& table, ReportPage& page,
                const std::vector<std::string>& scenarios,
                const std::vector<std::string>& variants) {
  page.md << "| odometry |";
  for (const auto& settings : {"paper", "laserslam"}) {
    for (const auto& s : scenarios) page.md << " " << s << ", " << settings_label(settings) << " |";
  }
  page.md << "\n|---|";
  for (std::size_t i = 0; i < 2 * scenarios.size(); ++i) page.md << "---|";
  page.md << "\n";
  for (const auto& variant : variants) {
    page.md << "| " << odometry_label("laserslam", variant) << " |";
    for (const auto& settings : {"paper", "laserslam"}) {
      for (const auto& s : scenarios) {
        const Stats st = page.results.stats(table, where(s, settings, variant), max_marker_error);
        page.md << " " << (st.runs == 0 ? "–" : cell(st)) << " |";
        if (st.runs > 0) {
          page.record("speed_" + key_part(s) + "_" + settings + "_" + key_part(variant) +
                          "_max_marker_error",
                      st);
        }
      }
    }
    page.md << "\n";
  }
}

// The speed with the lowest mean error in `means`.
std::string best_speed(const std::map<std::string, double>& means) {
  std::string arg;
  double lowest = INFINITY;
  for (const auto& [variant, mean] : means) {
    if (mean < lowest) {
      lowest = mean;
      arg = variant;
    }
  }
  return arg;
}

void speed_findings(ReportPage& page, const SpeedMeans& paper_means) {
  for (const auto& [scenario, expected] : std::vector<std::pair<std::string, std::string>>{
           {"corridor-open", "2.00 m/s"}, {"room", "1.35 m/s"}}) {
    if (!paper_means.count(scenario)) continue;
    const std::string found = best_speed(paper_means.at(scenario));
    page.findings.push_back(
        {"In " + scenario + " the lowest error comes with " + expected + " (paper's settings)",
         found == expected, "lowest mean max error at " + found,
         scenario == "room"
             ? "in the room the scan matcher corrects any assumed speed, so the speeds differ "
               "by less than the seeds' spread"
             : "our walker walks 1.2 m/s; with GMapping's matcher pulling the pose back along "
               "the corridor (the map's edge acts as a wall), a speed above the true one "
               "compensates the shrinking, as in the paper, but how much depends on the walk"});
  }
}

// Which noise set the head-motion walk errs like, and why.
void head_motion_finding(ReportPage& page,
                         const std::vector<std::pair<std::string, double>>& noise_means,
                         double head_motion) {
  std::string nearest;
  double distance = INFINITY;
  for (const auto& [variant, mean] : noise_means) {
    if (std::abs(mean - head_motion) < distance) {
      distance = std::abs(mean - head_motion);
      nearest = variant;
    }
  }
  if (!noise_means.empty() && std::isfinite(head_motion)) {
    double worst_noise = 0.0;
    for (const auto& entry : noise_means) worst_noise = std::max(worst_noise, entry.second);
    // The reason depends on which side of the noise sets the head-motion walk fell.
    const std::string why =
        head_motion > worst_noise
            ? "here head motion costs more than every noise set (" + fixed(head_motion) +
                  " m against at most " + fixed(worst_noise) +
                  " m), so none stands for it; the simulated head turns ±30° in yaw and tilts "
                  "±20° / ±15° at 0.4 Hz, and only about 1 % of the beams then meet floor or "
                  "ceiling, so the cost is in following the turns, not in lost beams (the exact "
                  "cause was not isolated)"
            : "in our simulation head motion reaches the SLAM only through the tilted scans, "
              "which the attitude projection straightens out; the paper's head motion also "
              "disturbed its odometry";
    page.findings.push_back(
        {"The head-motion walk (ideal odometry) errs like ideal odometry with noise <5, 5, 0>",
         nearest == "ideal <5,5,0>",
         "head motion " + fixed(head_motion) + " m; nearest noise set: " + nearest, why});
  }
}

}  // namespace

void speed_table(const ExperimentTable& table, ReportPage& page) {
  const std::vector<std::string> scenarios = unique_scenarios(table);
  const std::vector<std::string> variants = unique_variants(table, scenarios.front(), "laserslam");
  const SpeedLines lines = speed_lines(table, page, scenarios, variants);
  speed_rows(table, page, scenarios, variants);
  ChartOptions o;
  o.title = "Fixed walking speed: max marker error";
  o.x_label = "assumed walking speed (m/s), the walker walks 1.2 m/s +- 10 %";
  o.y_label = "max error (m)";
  page.chart("speed.png", line_chart(lines.series, o),
             "max marker error against the assumed speed");
  speed_findings(page, lines.paper_means);
}

void noise_table(const ExperimentTable& table, ReportPage& page) {
  page.md << "| scenario | odometry | paper's settings: max error (m) | laserslam's defaults: max "
             "error (m) |\n|---|---|---|---|\n";
  std::vector<std::string> names;
  ChartSeries p{"paper's settings", kPaperSettingsColor, {}, {}};
  ChartSeries l{"laserslam's defaults", kLaserslamColor, {}, {}};
  std::vector<std::pair<std::string, double>> noise_means;
  double head_motion = NAN;
  for (const std::string& scenario : unique_scenarios(table)) {
    for (const std::string& variant : unique_variants(table, scenario, "paper")) {
      const Stats sp =
          page.results.stats(table, where(scenario, "paper", variant), max_marker_error);
      const Stats sl =
          page.results.stats(table, where(scenario, "laserslam", variant), max_marker_error);
      page.md << "| " << scenario << " | " << odometry_label("both", variant) << " | " << cell(sp)
              << " | " << cell(sl) << " |\n";
      names.push_back(scenario == "corridor-head-motion" ? "head motion " + variant : variant);
      p.y.push_back(sp.mean());
      l.y.push_back(sl.mean());
      page.record(
          "noise_" + key_part(scenario) + "_" + key_part(variant) + "_paper_max_marker_error", sp);
      page.record(
          "noise_" + key_part(scenario) + "_" + key_part(variant) + "_laserslam_max_marker_error",
          sl);
      if (scenario == "corridor-head-motion" && variant == "ideal") head_motion = sp.mean();
      if (scenario != "corridor-head-motion") noise_means.push_back({variant, sp.mean()});
    }
  }
  ChartOptions o;
  o.title = "Noise on ideal odometry against head motion";
  o.y_label = "max error (m)";
  o.height_px = 460;
  page.chart("noise.png", bar_chart(names, {p, l}, o), "max marker error per noise set");
  head_motion_finding(page, noise_means, head_motion);
}

}  // namespace headslam_report
}  // namespace laserslam

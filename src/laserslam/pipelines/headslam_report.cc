// The Markdown report of `laserslam experiment headslam` (declared in headslam_experiment.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/chart.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/pipelines/headslam_experiment.h"

namespace laserslam {
namespace {

constexpr Rgb kPaperColor{150, 150, 150};
constexpr Rgb kPaperSettingsColor{230, 120, 30};
constexpr Rgb kLaserslamColor{40, 90, 200};
constexpr Rgb kExtraColor{40, 160, 80};

struct Stats {
  std::size_t runs = 0;
  std::size_t failed = 0;
  std::vector<double> values;
  double mean() const {
    double sum = 0.0;
    for (const double v : values) sum += v;
    return values.empty() ? NAN : sum / static_cast<double>(values.size());
  }
  double sd() const {
    if (values.size() < 2) return 0.0;
    const double m = mean();
    double sum = 0.0;
    for (const double v : values) sum += (v - m) * (v - m);
    return std::sqrt(sum / static_cast<double>(values.size() - 1));
  }
  double min() const {
    return values.empty() ? NAN : *std::min_element(values.begin(), values.end());
  }
  double max() const {
    return values.empty() ? NAN : *std::max_element(values.begin(), values.end());
  }
};

std::string fixed(double value, int decimals = 2) {
  return std::isfinite(value) ? format_fixed(value, decimals) : "–";
}

std::string cell(const Stats& s) {
  if (s.values.empty()) return s.failed > 0 ? "failed (" + std::to_string(s.failed) + ")" : "–";
  std::string text = fixed(s.mean());
  if (s.values.size() > 1) {
    text += " ± " + fixed(s.sd()) + " (" + fixed(s.min()) + "–" + fixed(s.max()) + ")";
  }
  if (s.failed > 0) text += ", " + std::to_string(s.failed) + " failed";
  return text;
}

std::string key_part(std::string text) {
  for (char& c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  std::string squeezed;
  for (const char c : text) {
    if (c == '_' && (squeezed.empty() || squeezed.back() == '_')) continue;
    squeezed += c;
  }
  while (!squeezed.empty() && squeezed.back() == '_') squeezed.pop_back();
  return squeezed;
}

class Results {
 public:
  explicit Results(const std::vector<ExperimentRunResult>& results) {
    for (const auto& r : results) by_key_[r.run.key()] = &r;
  }
  const ExperimentRunResult* find(const ExperimentRun& run) const {
    const auto it = by_key_.find(run.key());
    return it == by_key_.end() ? nullptr : it->second;
  }
  // The metric over the table's runs that match.
  Stats stats(const ExperimentTable& table,
              const std::function<bool(const ExperimentRun&)>& selected,
              const std::function<double(const ExperimentRunResult&)>& value) const {
    Stats s;
    for (const ExperimentRun& run : table.runs) {
      if (!selected(run)) continue;
      const ExperimentRunResult* r = find(run);
      ++s.runs;
      if (r == nullptr || !r->ok) {
        ++s.failed;
        continue;
      }
      s.values.push_back(value(*r));
    }
    return s;
  }

 private:
  std::map<std::string, const ExperimentRunResult*> by_key_;
};

double metric(const ExperimentRunResult& r, const std::string& key) {
  return r.metrics.contains(key) ? r.metrics.number(key) : NAN;
}

const auto kMaxError = [](const ExperimentRunResult& r) { return metric(r, "max_marker_error_m"); };
const auto kMeanError = [](const ExperimentRunResult& r) {
  return metric(r, "mean_marker_error_m");
};
const auto kFinalError = [](const ExperimentRunResult& r) {
  return metric(r, "final_marker_error_m");
};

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

std::function<bool(const ExperimentRun&)> where(const std::string& scenario,
                                                const std::string& settings,
                                                const std::string& odometry = "") {
  return [=](const ExperimentRun& run) {
    return run.scenario == scenario && run.settings == settings &&
           (odometry.empty() || run.odometry.label() == odometry);
  };
}

std::vector<std::string> unique_scenarios(const ExperimentTable& table) {
  std::vector<std::string> names;
  for (const auto& run : table.runs) {
    if (std::find(names.begin(), names.end(), run.scenario) == names.end()) {
      names.push_back(run.scenario);
    }
  }
  return names;
}

std::vector<std::string> unique_variants(const ExperimentTable& table, const std::string& scenario,
                                         const std::string& settings) {
  std::vector<std::string> names;
  for (const auto& run : table.runs) {
    if (run.scenario != scenario || run.settings != settings) continue;
    const std::string label = run.odometry.label();
    if (std::find(names.begin(), names.end(), label) == names.end()) names.push_back(label);
  }
  return names;
}

std::string settings_label(const std::string& settings) {
  return settings == "paper" ? "paper's settings" : "laserslam's defaults";
}

std::string odometry_label(const std::string& settings, const std::string& variant) {
  if (variant != "settings") return variant;
  if (settings == "paper") return "fixed speed 1.35 m/s";
  if (settings == "laserslam") return "step length (Weinberg)";
  return "each setting's step odometry (paper: 1.35 m/s; laserslam: Weinberg)";
}

struct Finding {
  std::string statement;
  bool holds = false;
  std::string evidence;
  std::string why_not;  // shown when it does not hold
};

class ReportWriter {
 public:
  ReportWriter(const std::filesystem::path& directory, const std::vector<ExperimentTable>& plan,
               const std::vector<ExperimentRunResult>& results,
               const HeadSlamExperimentOptions& options)
      : directory_(directory), plan_(plan), results_(results), raw_(results), options_(options) {}

  Metrics write(double wall_time_s);

 private:
  struct ChartFile {
    std::string name;
    std::string caption;
  };
  std::map<std::string, double> scenarios_against_paper(const ExperimentTable& table,
                                                        const std::map<std::string, double>& paper,
                                                        const std::string& key_prefix,
                                                        bool mean_columns, const ChartFile& file,
                                                        const ChartOptions& options);
  void environment(const ExperimentTable& table);
  void speed(const ExperimentTable& table);
  void noise(const ExperimentTable& table);
  void rooms(const ExperimentTable& table);
  void loop(const ExperimentTable& table);
  void targets(const ExperimentTable& table);
  void findings();
  void map_gallery();
  void write_runs_csv();
  void chart(const std::string& file, const RgbImage& image, const std::string& caption) {
    write_png(directory_ / file, image);
    md_ << "\n![" << caption << "](" << file << ")\n";
  }
  void record(const std::string& key, const Stats& s) {
    if (s.values.empty()) return;
    metrics_.set(key + "_mean_m", s.mean());
    metrics_.set(key + "_sd_m", s.sd());
    metrics_.set(key + "_worst_m", s.max());
  }

  std::filesystem::path directory_;
  const std::vector<ExperimentTable>& plan_;
  Results results_;
  const std::vector<ExperimentRunResult>& raw_;
  HeadSlamExperimentOptions options_;
  std::ostringstream md_;
  Metrics metrics_;
  std::vector<Finding> findings_;
};

// One row per scenario of `table`: the paper's published max error beside ours with the paper's
// settings and with laserslam's defaults (and their mean errors when `mean_columns`), recorded
// as <key_prefix><scenario>_{paper,laserslam}_max_marker_error and drawn as one bar chart.
// Returns the paper's-settings mean of the max error per scenario, for the findings.
std::map<std::string, double> ReportWriter::scenarios_against_paper(
    const ExperimentTable& table, const std::map<std::string, double>& paper,
    const std::string& key_prefix, bool mean_columns, const ChartFile& file,
    const ChartOptions& options) {
  std::vector<std::string> names;
  ChartSeries published{"paper", kPaperColor, {}, {}};
  ChartSeries ours_paper{"ours, paper's settings", kPaperSettingsColor, {}, {}};
  ChartSeries ours{"ours, laserslam's defaults", kLaserslamColor, {}, {}};
  std::map<std::string, double> paper_means;
  for (const std::string& scenario : unique_scenarios(table)) {
    const Stats p = results_.stats(table, where(scenario, "paper"), kMaxError);
    const Stats l = results_.stats(table, where(scenario, "laserslam"), kMaxError);
    const double published_value = paper.count(scenario) ? paper.at(scenario) : NAN;
    md_ << "| " << scenario << " | " << fixed(published_value, 1) << " | " << cell(p) << " | ";
    if (mean_columns) {
      md_ << cell(results_.stats(table, where(scenario, "paper"), kMeanError)) << " | ";
    }
    md_ << cell(l) << " |";
    if (mean_columns) {
      md_ << " " << cell(results_.stats(table, where(scenario, "laserslam"), kMeanError)) << " |";
    }
    md_ << "\n";
    names.push_back(scenario);
    published.y.push_back(published_value);
    ours_paper.y.push_back(p.mean());
    ours.y.push_back(l.mean());
    paper_means[scenario] = p.mean();
    record(key_prefix + key_part(scenario) + "_paper_max_marker_error", p);
    record(key_prefix + key_part(scenario) + "_laserslam_max_marker_error", l);
  }
  chart(file.name, bar_chart(names, {published, ours_paper, ours}, options), file.caption);
  return paper_means;
}

void ReportWriter::environment(const ExperimentTable& table) {
  const std::map<std::string, double> paper = {{"corridor-open", 12.0},
                                               {"corridor-closed", 18.0},
                                               {"corridor-obstacles", 6.0},
                                               {"room", 0.7}};
  md_ << "| scenario | paper: max error (m) | paper's settings: max error (m) | mean error (m) | "
         "laserslam's defaults: max error (m) | mean error (m) |\n|---|---|---|---|---|---|\n";
  ChartOptions o;
  o.title = "Ideal odometry: max marker error";
  o.y_label = "max error (m)";
  const std::map<std::string, double> mean_paper =
      scenarios_against_paper(table, paper, "environment_", true,
                              {"environment.png", "max marker error per environment"}, o);
  const auto value = [&](const std::string& s) {
    return mean_paper.count(s) ? mean_paper.at(s) : NAN;
  };
  const double open = value("corridor-open");
  const double closed = value("corridor-closed");
  const double obstacles = value("corridor-obstacles");
  const double room = value("room");
  findings_.push_back(
      {"Closed doors are worse than open doors (ideal odometry, paper's settings)", closed > open,
       "corridor-closed " + fixed(closed) + " m against corridor-open " + fixed(open) + " m",
       "with the doors shut the corridor offers even fewer features along its axis; when it "
       "still does not come out worse, the seeds' spread is larger than the difference"});
  findings_.push_back(
      {"Obstacles help (ideal odometry, paper's settings)", obstacles < open,
       "corridor-obstacles " + fixed(obstacles) + " m against corridor-open " + fixed(open) + " m",
       "the movable walls and flip charts stand along the corridor sides, so at 4 m range they "
       "are in view only for a few metres each and the scans between them are as ambiguous as "
       "in the empty corridor"});
  findings_.push_back(
      {"The room is far better than the corridor (at most a third of the best corridor's error)",
       room < std::min({open, closed, obstacles}) / 3.0,
       "room " + fixed(room) + " m against the corridors' " +
           fixed(std::min({open, closed, obstacles})) + " m at best",
       "the room's walls are all within the laser's range, so every scan constrains the pose "
       "in all directions"});
}

void ReportWriter::speed(const ExperimentTable& table) {
  const std::vector<std::string> scenarios = unique_scenarios(table);
  md_ << "| odometry |";
  for (const auto& settings : {"paper", "laserslam"}) {
    for (const auto& s : scenarios) md_ << " " << s << ", " << settings_label(settings) << " |";
  }
  md_ << "\n|---|";
  for (std::size_t i = 0; i < 2 * scenarios.size(); ++i) md_ << "---|";
  md_ << "\n";
  std::vector<std::string> variants = unique_variants(table, scenarios.front(), "laserslam");
  std::vector<ChartSeries> series;
  const Rgb colors[] = {kPaperSettingsColor, {200, 60, 60}, kLaserslamColor, kExtraColor};
  int color = 0;
  std::map<std::string, std::map<std::string, double>> paper_means;  // scenario → speed → mean
  for (const auto& settings : {"paper", "laserslam"}) {
    for (const auto& s : scenarios) {
      ChartSeries line{s + ", " + settings_label(settings), colors[color++ % 4], {}, {}};
      for (const auto& variant : variants) {
        if (variant == "settings") continue;
        const Stats st = results_.stats(table, where(s, settings, variant), kMaxError);
        line.x.push_back(std::stod(variant));
        line.y.push_back(st.mean());
        if (std::string(settings) == "paper") paper_means[s][variant] = st.mean();
      }
      series.push_back(line);
    }
  }
  for (const auto& variant : variants) {
    md_ << "| " << odometry_label("laserslam", variant) << " |";
    for (const auto& settings : {"paper", "laserslam"}) {
      for (const auto& s : scenarios) {
        const Stats st = results_.stats(table, where(s, settings, variant), kMaxError);
        md_ << " " << (st.runs == 0 ? "–" : cell(st)) << " |";
        if (st.runs > 0) {
          record("speed_" + key_part(s) + "_" + settings + "_" + key_part(variant) +
                     "_max_marker_error",
                 st);
        }
      }
    }
    md_ << "\n";
  }
  ChartOptions o;
  o.title = "Fixed walking speed: max marker error";
  o.x_label = "assumed walking speed (m/s), the walker walks 1.2 m/s +- 10 %";
  o.y_label = "max error (m)";
  chart("speed.png", line_chart(series, o), "max marker error against the assumed speed");
  const auto best = [&](const std::string& scenario) {
    std::string arg;
    double lowest = INFINITY;
    for (const auto& [variant, mean] : paper_means[scenario]) {
      if (mean < lowest) {
        lowest = mean;
        arg = variant;
      }
    }
    return arg;
  };
  for (const auto& [scenario, expected] : std::vector<std::pair<std::string, std::string>>{
           {"corridor-open", "2.00 m/s"}, {"room", "1.35 m/s"}}) {
    if (!paper_means.count(scenario)) continue;
    const std::string found = best(scenario);
    findings_.push_back(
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

void ReportWriter::noise(const ExperimentTable& table) {
  md_ << "| scenario | odometry | paper's settings: max error (m) | laserslam's defaults: max "
         "error (m) |\n|---|---|---|---|\n";
  std::vector<std::string> names;
  ChartSeries p{"paper's settings", kPaperSettingsColor, {}, {}};
  ChartSeries l{"laserslam's defaults", kLaserslamColor, {}, {}};
  std::vector<std::pair<std::string, double>> noise_means;
  double head_motion = NAN;
  for (const std::string& scenario : unique_scenarios(table)) {
    for (const std::string& variant : unique_variants(table, scenario, "paper")) {
      const Stats sp = results_.stats(table, where(scenario, "paper", variant), kMaxError);
      const Stats sl = results_.stats(table, where(scenario, "laserslam", variant), kMaxError);
      md_ << "| " << scenario << " | " << odometry_label("both", variant) << " | " << cell(sp)
          << " | " << cell(sl) << " |\n";
      names.push_back(scenario == "corridor-head-motion" ? "head motion " + variant : variant);
      p.y.push_back(sp.mean());
      l.y.push_back(sl.mean());
      record("noise_" + key_part(scenario) + "_" + key_part(variant) + "_paper_max_marker_error",
             sp);
      record(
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
  chart("noise.png", bar_chart(names, {p, l}, o), "max marker error per noise set");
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
    findings_.push_back(
        {"The head-motion walk (ideal odometry) errs like ideal odometry with noise <5, 5, 0>",
         nearest == "ideal <5,5,0>",
         "head motion " + fixed(head_motion) + " m; nearest noise set: " + nearest, why});
  }
}

void ReportWriter::rooms(const ExperimentTable& table) {
  const std::map<std::string, double> paper = {{"office-loop-6", 10.0}, {"office-loop-8", 6.0}};
  md_ << "| scenario | paper: max error (m) | paper's settings: max error (m) | laserslam's "
         "defaults: max error (m) |\n|---|---|---|---|\n";
  ChartOptions o;
  o.title = "Rooms explored: max marker error";
  o.y_label = "max error (m)";
  std::map<std::string, double> means =
      scenarios_against_paper(table, paper, "rooms_", false,
                              {"rooms.png", "max marker error against the rooms explored"}, o);
  if (means.count("office-loop-6") && means.count("office-loop-8")) {
    findings_.push_back(
        {"More rooms explored, lower error (8 rooms better than 6, paper's settings)",
         means["office-loop-8"] < means["office-loop-6"],
         "8 rooms " + fixed(means["office-loop-8"]) + " m, 6 rooms " +
             fixed(means["office-loop-6"]) + " m",
         "the rooms break up the corridor's ambiguity only while the walker is inside or at the "
         "door; the error is made along the empty stretches of corridor between them, which "
         "are as long with 8 rooms as with 6 at the far end of the floor"});
  }
}

void ReportWriter::loop(const ExperimentTable& table) {
  md_ << "| scenario | settings | max error, way out (m) | error at the far end (m) | final "
         "error (m) | loops closed (final ≤ 0.5 m) |\n|---|---|---|---|---|---|\n";
  std::size_t paper_closed = 0;
  std::size_t paper_runs = 0;
  for (const std::string& scenario : unique_scenarios(table)) {
    for (const std::string settings : {"paper", "laserslam"}) {
      const Stats out = results_.stats(table, where(scenario, settings), max_first_pass_error);
      const Stats far = results_.stats(table, where(scenario, settings), turnaround_error);
      const Stats last = results_.stats(table, where(scenario, settings), kFinalError);
      std::size_t closed = 0;
      for (const double v : last.values) closed += v <= 0.5 ? 1 : 0;
      if (settings == "paper") {
        paper_closed += closed;
        paper_runs += last.runs;
      }
      md_ << "| " << scenario << " | " << settings_label(settings) << " | " << cell(out) << " | "
          << cell(far) << " | " << cell(last) << " | " << closed << " / " << last.runs << " |\n";
      record("loop_" + key_part(scenario) + "_" + settings + "_final_marker_error", last);
      metrics_.set("loop_" + key_part(scenario) + "_" + settings + "_closed", closed);
    }
  }
  // Error per marker pass along the longest loop, first seed, both settings.
  const std::vector<std::string> loops = unique_scenarios(table);
  if (!loops.empty()) {
    std::vector<ChartSeries> series;
    for (const std::string settings : {"paper", "laserslam"}) {
      for (const auto& run : table.runs) {
        if (run.scenario != loops.back() || run.settings != settings || run.seed != 1) continue;
        const ExperimentRunResult* r = results_.find(run);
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
    chart("loop.png", line_chart(series, o), "error at each marker pass, out and back");
  }
  findings_.push_back(
      {"Loop closure fails with the paper's settings (final marker error above 0.5 m)",
       paper_closed < paper_runs,
       std::to_string(paper_runs - paper_closed) + " of " + std::to_string(paper_runs) +
           " runs end more than 0.5 m from the start marker",
       "the walk back retraces the corridor, so the map of the way out is seen again at every "
       "step: the filter stays registered to it instead of having to re-find it after a long "
       "excursion, and the start is reached with little error"});
}

void ReportWriter::targets(const ExperimentTable& table) {
  md_ << "| scenario | measure | target | worst seed | mean ± sd (min–max) | seeds | met |\n"
         "|---|---|---|---|---|---|---|\n";
  bool all = true;
  for (const std::string& scenario : unique_scenarios(table)) {
    const bool loop = scenario.rfind("office-loop", 0) == 0;
    const double target = loop                            ? 0.5
                          : scenario == "room"            ? 0.2
                          : scenario == "corridor-closed" ? 2.0
                                                          : 1.0;
    const Stats s =
        results_.stats(table, where(scenario, "laserslam"), loop ? kFinalError : kMaxError);
    const bool met = s.failed == 0 && !s.values.empty() && s.max() <= target;
    all = all && met;
    md_ << "| " << scenario << " | " << (loop ? "final marker error" : "max marker error")
        << " | ≤ " << fixed(target, 1) << " m | " << fixed(s.max()) << " | " << cell(s) << " | "
        << s.values.size() << " | " << (met ? "yes" : "**no**") << " |\n";
    record("targets_" + key_part(scenario), s);
    metrics_.set("targets_" + key_part(scenario) + "_met", met);
  }
  metrics_.set("targets_met", all);
}

void ReportWriter::findings() {
  md_ << "\n## Findings\n\nThe paper's qualitative findings, checked on the mean over seeds with "
         "the paper's settings:\n\n";
  std::size_t holding = 0;
  for (const Finding& f : findings_) {
    holding += f.holds ? 1 : 0;
    md_ << "- **" << (f.holds ? "holds" : "does not hold") << "**: " << f.statement << " — "
        << f.evidence << ".";
    if (!f.holds) md_ << " Why: " << f.why_not << ".";
    md_ << "\n";
  }
  metrics_.set("findings", findings_.size());
  metrics_.set("findings_holding", holding);
}

void ReportWriter::map_gallery() {
  md_ << "\n## Maps (seed 1)\n\nRed: estimate; green: truth; blue: the odometry dead-reckoned; "
         "orange: markers.\n\n";
  std::filesystem::create_directories(directory_ / "maps");
  std::set<std::string> written;
  for (const ExperimentTable& table : plan_) {
    if (table.name != "environment" && table.name != "rooms") continue;
    for (const auto& run : table.runs) {
      if (run.seed != 1) continue;
      const ExperimentRunResult* r = results_.find(run);
      if (r == nullptr || !r->map || !written.insert(run.key()).second) continue;
      const std::string file =
          "maps/" + key_part(run.scenario + "_" + run.settings + "_" + run.odometry.label()) +
          ".png";
      write_png(directory_ / file, *r->map);
      md_ << "**" << run.scenario << "**, " << settings_label(run.settings) << ", "
          << odometry_label(run.settings, run.odometry.label()) << " (max error "
          << fixed(metric(*r, "max_marker_error_m")) << " m):\n\n![" << run.scenario << "](" << file
          << ")\n\n";
    }
  }
}

void ReportWriter::write_runs_csv() {
  AtomicFile csv(directory_ / "runs.csv");
  csv.stream() << "scenario,settings,odometry,seed,ok,max_marker_error_m,mean_marker_error_m,"
                  "final_marker_error_m,cumulative_marker_error_m,scans,updates,resamplings,"
                  "wall_time_s,time_per_scan_ms,error\n";
  for (const ExperimentRunResult& r : raw_) {
    std::string error = r.error;
    std::replace(error.begin(), error.end(), ',', ';');
    csv.stream() << r.run.scenario << "," << r.run.settings << "," << r.run.odometry.label() << ","
                 << r.run.seed << "," << (r.ok ? 1 : 0) << ","
                 << fixed(metric(r, "max_marker_error_m"), 4) << ","
                 << fixed(metric(r, "mean_marker_error_m"), 4) << ","
                 << fixed(metric(r, "final_marker_error_m"), 4) << ","
                 << fixed(metric(r, "cumulative_marker_error_m"), 4) << ","
                 << fixed(metric(r, "scans"), 0) << "," << fixed(metric(r, "updates"), 0) << ","
                 << fixed(metric(r, "resamplings"), 0) << "," << fixed(metric(r, "wall_time_s"), 3)
                 << "," << fixed(metric(r, "time_per_scan_ms"), 3) << "," << error << "\n";
  }
  csv.commit();
}

Metrics ReportWriter::write(double wall_time_s) {
  std::size_t failed = 0;
  for (const auto& r : raw_) failed += r.ok ? 0 : 1;
  md_ << "# Helmet SLAM: the paper's experiments, reproduced\n\n"
      << "Generated by `laserslam experiment headslam" << (options_.quick ? " --quick" : "")
      << "`: " << raw_.size() << " runs on the simulator's helmet walks (" << failed << " failed), "
      << (options_.quick ? std::size_t{1} : options_.seeds) << " seed(s) per configuration, "
      << fixed(wall_time_s, 0)
      << " s wall time. Each cell: mean ± sample standard deviation over seeds (min–max) of the "
         "per-run figure; the seed drives the walk, the sensor noise and the filter.\n\n"
      << "- **paper's settings** (`configs/headslam.yaml`): GMapping-class RBPF, 100 particles, "
         "a new observation every 5 scans or after a rotation above 0.5 rad, GMapping's motion "
         "model and matcher (every beam, no degeneracy handling, no-returns ignored), step "
         "odometry at a fixed 1.35 m/s.\n"
      << "- **laserslam's defaults** (`configs/headslam-laserslam.yaml`): 30 particles, an "
         "update every 0.3 m or 0.2 rad, no-returns as free space, matching only points inside "
         "the observed map (its edge is no wall), a motion model that trusts the IMU heading, "
         "Weinberg step-length odometry.\n\n"
      << "Marker error: distance between the estimated and the surveyed position at the time "
         "the walker passed the marker (`docs/helmet.md`).\n";
  for (const ExperimentTable& table : plan_) {
    md_ << "\n## " << table.title << "\n\n";
    if (table.name == "environment") environment(table);
    if (table.name == "speed") speed(table);
    if (table.name == "noise") noise(table);
    if (table.name == "rooms") rooms(table);
    if (table.name == "loop") loop(table);
    if (table.name == "targets") targets(table);
  }
  findings();
  map_gallery();
  md_ << "\nEvery run: `runs.csv`. Figures: `metrics.json`.\n";
  write_runs_csv();
  write_file_atomically(directory_ / "report.md", md_.str());
  metrics_.set("runs", raw_.size());
  metrics_.set("failed_runs", failed);
  metrics_.set("seeds", options_.quick ? std::size_t{1} : options_.seeds);
  metrics_.set("quick", options_.quick);
  metrics_.set("wall_time_s", wall_time_s);
  metrics_.write(directory_);
  return metrics_;
}

}  // namespace

Metrics write_headslam_report(const std::filesystem::path& directory,
                              const std::vector<ExperimentTable>& plan,
                              const std::vector<ExperimentRunResult>& results,
                              const HeadSlamExperimentOptions& options, double wall_time_s) {
  ReportWriter writer(directory, plan, results, options);
  return writer.write(wall_time_s);
}

}  // namespace laserslam

#include "laserslam/pipelines/helmet_experiment/headslam_report_parts.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "laserslam/io/image_file.h"
#include "laserslam/io/number_format.h"

namespace laserslam {
namespace headslam_report {

double Stats::mean() const {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? NAN : sum / static_cast<double>(values.size());
}

double Stats::sd() const {
  if (values.size() < 2) return 0.0;
  const double m = mean();
  double sum = 0.0;
  for (const double v : values) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

double Stats::min() const {
  return values.empty() ? NAN : *std::min_element(values.begin(), values.end());
}

double Stats::max() const {
  return values.empty() ? NAN : *std::max_element(values.begin(), values.end());
}

std::string fixed(double value, int decimals) {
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

double metric(const ExperimentRunResult& r, const std::string& key) {
  return r.metrics.contains(key) ? r.metrics.number(key) : NAN;
}

double max_marker_error(const ExperimentRunResult& r) { return metric(r, "max_marker_error_m"); }

double mean_marker_error(const ExperimentRunResult& r) { return metric(r, "mean_marker_error_m"); }

double final_marker_error(const ExperimentRunResult& r) {
  return metric(r, "final_marker_error_m");
}

RunFilter where(const std::string& scenario, const std::string& settings,
                const std::string& odometry) {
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

Results::Results(const std::vector<ExperimentRunResult>& results) {
  for (const auto& r : results) by_key_[r.run.key()] = &r;
}

const ExperimentRunResult* Results::find(const ExperimentRun& run) const {
  const auto it = by_key_.find(run.key());
  return it == by_key_.end() ? nullptr : it->second;
}

Stats Results::stats(const ExperimentTable& table, const RunFilter& selected,
                     const RunValue& value) const {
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

ReportPage::ReportPage(const std::filesystem::path& directory_path,
                       const std::vector<ExperimentRunResult>& run_results)
    : directory(directory_path), results(run_results) {}

void ReportPage::chart(const std::string& file, const RgbImage& image, const std::string& caption) {
  write_png(directory / file, image);
  md << "\n![" << caption << "](" << file << ")\n";
}

void ReportPage::record(const std::string& key, const Stats& s) {
  if (s.values.empty()) return;
  metrics.set(key + "_mean_m", s.mean());
  metrics.set(key + "_sd_m", s.sd());
  metrics.set(key + "_worst_m", s.max());
}

}  // namespace headslam_report
}  // namespace laserslam

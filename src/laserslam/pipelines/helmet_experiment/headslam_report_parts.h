#pragma once
// The pieces of the `laserslam experiment headslam` report (write_headslam_report in
// headslam_experiment.h) that its files share: statistics over a table's runs, cell formatting,
// metric keys, the page the sections write into, and one function per table. Internal to the
// pipelines module, not part of its API.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "laserslam/io/image.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/helmet_experiment/headslam_experiment.h"

namespace laserslam {
namespace headslam_report {

constexpr Rgb kPaperColor{150, 150, 150};
constexpr Rgb kPaperSettingsColor{230, 120, 30};
constexpr Rgb kLaserslamColor{40, 90, 200};
constexpr Rgb kExtraColor{40, 160, 80};

// One figure over the runs of a table cell: the values of the runs that succeeded.
struct Stats {
  std::size_t runs = 0;
  std::size_t failed = 0;
  std::vector<double> values;
  double mean() const;  // NaN when there are no values
  double sd() const;    // sample standard deviation; 0 for fewer than two values
  double min() const;   // NaN when there are no values
  double max() const;   // NaN when there are no values
};

// `value` with `decimals` decimals, "–" when not finite.
std::string fixed(double value, int decimals = 2);

// A table cell: "mean ± sd (min–max)", with the failed runs counted.
std::string cell(const Stats& s);

// `text` as part of a metric key: runs of other than letters and digits become one '_'.
std::string key_part(std::string text);

// A run's metric, NaN when it has none.
double metric(const ExperimentRunResult& r, const std::string& key);
double max_marker_error(const ExperimentRunResult& r);
double mean_marker_error(const ExperimentRunResult& r);
double final_marker_error(const ExperimentRunResult& r);

using RunFilter = std::function<bool(const ExperimentRun&)>;
using RunValue = std::function<double(const ExperimentRunResult&)>;

// The runs of `scenario` with `settings` (and the odometry labelled `odometry`, when given).
RunFilter where(const std::string& scenario, const std::string& settings,
                const std::string& odometry = "");

// The scenarios of a table, and the odometry labels of one scenario and settings, in plan order.
std::vector<std::string> unique_scenarios(const ExperimentTable& table);
std::vector<std::string> unique_variants(const ExperimentTable& table, const std::string& scenario,
                                         const std::string& settings);

std::string settings_label(const std::string& settings);  // "paper's settings", ...
// How a row names its odometry; `settings` "paper", "laserslam" or another word for both.
std::string odometry_label(const std::string& settings, const std::string& variant);

// The experiment's results, looked up by run.
class Results {
 public:
  explicit Results(const std::vector<ExperimentRunResult>& results);
  const ExperimentRunResult* find(const ExperimentRun& run) const;  // nullptr when not run
  // The metric over the table's runs that match.
  Stats stats(const ExperimentTable& table, const RunFilter& selected, const RunValue& value) const;

 private:
  std::map<std::string, const ExperimentRunResult*> by_key_;
};

// One of the paper's qualitative findings, checked on our runs.
struct Finding {
  std::string statement;
  bool holds = false;
  std::string evidence;
  std::string why_not;  // shown when it does not hold
};

// What the report's sections write into: the Markdown text, the figures of metrics.json and the
// findings; charts go to files in `directory` as they are drawn.
struct ReportPage {
  ReportPage(const std::filesystem::path& directory_path,
             const std::vector<ExperimentRunResult>& run_results);

  // Writes `image` to directory/file and shows it in the text.
  void chart(const std::string& file, const RgbImage& image, const std::string& caption);
  // <key>_mean_m, <key>_sd_m and <key>_worst_m of `s`, when it has values.
  void record(const std::string& key, const Stats& s);

  std::filesystem::path directory;
  Results results;
  std::ostringstream md;
  Metrics metrics;
  std::vector<Finding> findings;
};

// The report's tables, one function each: the rows, the chart, the metrics and the findings.
// One row per scenario (headslam_report_scenarios.cc):
void environment_table(const ExperimentTable& table, ReportPage& page);
void rooms_table(const ExperimentTable& table, ReportPage& page);
void targets_table(const ExperimentTable& table, ReportPage& page);
// One row per odometry variant (headslam_report_odometry.cc):
void speed_table(const ExperimentTable& table, ReportPage& page);
void noise_table(const ExperimentTable& table, ReportPage& page);
// The errors along the way out and back (headslam_report_loop.cc):
void loop_table(const ExperimentTable& table, ReportPage& page);

}  // namespace headslam_report
}  // namespace laserslam

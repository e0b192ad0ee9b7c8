// The helmet experiment plan: one table per experiment of the paper with the paper's variants,
// both settings, several seeds (the targets at least 5), a subset of tables on request; and a
// tiny run of it through to the report.
#include "laserslam/pipelines/helmet_experiment/headslam_experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include "laserslam/common/error.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

const ExperimentTable& table_named(const std::vector<ExperimentTable>& plan,
                                   const std::string& name) {
  const auto it = std::find_if(plan.begin(), plan.end(),
                               [&](const ExperimentTable& t) { return t.name == name; });
  if (it == plan.end()) throw std::runtime_error("no table " + name);
  return *it;
}

std::set<std::string> labels(const ExperimentTable& table, const std::string& settings) {
  std::set<std::string> out;
  for (const auto& run : table.runs) {
    if (run.settings == settings) out.insert(run.odometry.label());
  }
  return out;
}

std::set<std::uint64_t> seeds_of(const ExperimentTable& table) {
  std::set<std::uint64_t> out;
  for (const auto& run : table.runs) out.insert(run.seed);
  return out;
}

TEST(HeadSlamExperimentPlan, HasOneTablePerExperimentOfThePaper) {
  HeadSlamExperimentOptions options;
  options.seeds = 3;
  const auto plan = headslam_experiment_plan(options);
  std::vector<std::string> names;
  for (const auto& table : plan) names.push_back(table.name);
  EXPECT_EQ(names, headslam_experiment_tables());

  const auto& speed = table_named(plan, "speed");
  EXPECT_EQ(labels(speed, "paper"),
            (std::set<std::string>{"0.50 m/s", "1.00 m/s", "1.35 m/s", "1.60 m/s", "2.00 m/s"}));
  EXPECT_TRUE(labels(speed, "laserslam").count("settings"));
  EXPECT_TRUE(labels(table_named(plan, "noise"), "paper").count("ideal <5,5,0>"));
  std::set<std::string> loops;
  for (const auto& run : table_named(plan, "rooms").runs) loops.insert(run.scenario);
  EXPECT_EQ(loops, (std::set<std::string>{"office-loop-6", "office-loop-7", "office-loop-8"}));
  EXPECT_EQ(seeds_of(speed), (std::set<std::uint64_t>{1, 2, 3}));
}

TEST(HeadSlamExperimentPlan, TargetsTakeAtLeastFiveSeedsWithLaserslamsDefaults) {
  HeadSlamExperimentOptions options;
  options.seeds = 2;
  const auto plan = headslam_experiment_plan(options);
  const auto& targets = table_named(plan, "targets");
  EXPECT_EQ(seeds_of(targets).size(), 5U);
  for (const auto& run : targets.runs) EXPECT_EQ(run.settings, "laserslam");
}

TEST(HeadSlamExperimentPlan, ChosenTablesOnly) {
  HeadSlamExperimentOptions options;
  options.tables = {"targets", "environment"};
  const auto plan = headslam_experiment_plan(options);
  ASSERT_EQ(plan.size(), 2U);
  EXPECT_EQ(plan[0].name, "environment");  // report order, not the order asked
  EXPECT_EQ(plan[1].name, "targets");
}

TEST(HeadSlamExperimentPlan, UnknownTableNamesTheKnownOnes) {
  HeadSlamExperimentOptions options;
  options.tables = {"speeds"};
  try {
    headslam_experiment_plan(options);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown table 'speeds' (known: environment"),
              std::string::npos)
        << error.what();
  }
}

TEST(HeadSlamExperiment, RunsThroughToTheReport) {
  HeadSlamExperimentOptions options;
  options.quick = true;
  options.tables = {"environment"};
  options.particles = 3;
  options.max_duration_s = 6.0;
  options.threads = 2;
  const auto plan = headslam_experiment_plan(options);
  const auto results = run_headslam_experiments(plan, options);
  ASSERT_EQ(results.size(), 8U);  // 4 walks × 2 settings × 1 seed
  for (const auto& r : results) {
    EXPECT_TRUE(r.ok) << r.run.key() << ": " << r.error;
    EXPECT_GE(r.metrics.number("markers"), 1.0) << r.run.key();
    // Six seconds of walk with ideal odometry: laserslam's estimate is still near the truth (the
    // paper's settings may already slide along the corridor, as in the paper).
    if (r.run.settings == "laserslam") {
      EXPECT_LT(r.metrics.number("max_marker_error_m"), 0.5) << r.run.key();
    }
  }
  const testing::TemporaryDirectory dir;
  const Metrics metrics = write_headslam_report(dir.path(), plan, results, options, 1.0);
  EXPECT_EQ(metrics.number("failed_runs"), 0.0);
  EXPECT_EQ(metrics.number("runs"), 8.0);
  EXPECT_TRUE(metrics.contains("environment_room_laserslam_max_marker_error_mean_m"));
  EXPECT_FALSE(metrics.contains("targets_met"));  // not asked for
  EXPECT_NE(
      testing::read_text_file(dir.path() / "report.md").find("Ideal odometry: the environment"),
      std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "runs.csv"));
}

// The runs go in parallel, each with its own seed and results: one thread or two, the same
// figures.
TEST(HeadSlamExperiment, ResultsDoNotDependOnTheThreadCount) {
  HeadSlamExperimentOptions options;
  options.particles = 3;
  options.max_duration_s = 4.0;
  ExperimentTable table{"environment", "Ideal odometry: the environment", {}};
  OdometryVariant ideal;
  ideal.kind = OdometryVariant::Kind::kIdeal;
  table.runs = {{"corridor-open", "laserslam", ideal, 1},
                {"room", "paper", ideal, 1},
                {"room", "laserslam", OdometryVariant{}, 2}};
  options.threads = 1;
  const auto one = run_headslam_experiments({table}, options);
  options.threads = 2;
  const auto two = run_headslam_experiments({table}, options);
  ASSERT_EQ(one.size(), 3U);
  ASSERT_EQ(two.size(), 3U);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_TRUE(one[i].ok && two[i].ok) << one[i].error << two[i].error;
    EXPECT_EQ(one[i].run.key(), two[i].run.key());
    EXPECT_EQ(one[i].markers.size(), two[i].markers.size());
    for (const char* key : {"max_marker_error_m", "mean_marker_error_m", "final_marker_error_m",
                            "scans", "updates"}) {
      EXPECT_EQ(one[i].metrics.number(key), two[i].metrics.number(key)) << one[i].run.key() << key;
    }
  }
}

// Fields of one CSV line, quotes (RFC 4180) kept around a field that has them.
std::size_t csv_field_count(const std::string& line) {
  std::size_t fields = 1;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

TEST(HeadSlamExperiment, RunsCsvQuotesTheOdometryLabelsThatHoldCommas) {
  HeadSlamExperimentOptions options;
  options.quick = true;
  options.tables = {"noise"};
  const auto plan = headslam_experiment_plan(options);
  std::vector<ExperimentRunResult> results;
  for (const auto& run : plan.front().runs) {
    ExperimentRunResult r;
    r.run = run;
    r.ok = true;
    r.metrics.set("max_marker_error_m", 1.0);
    results.push_back(r);
  }
  const testing::TemporaryDirectory dir;
  write_headslam_report(dir.path(), plan, results, options, 1.0);
  std::istringstream csv(testing::read_text_file(dir.path() / "runs.csv"));
  std::string line;
  std::getline(csv, line);
  const std::size_t columns = csv_field_count(line);
  std::size_t rows = 0;
  bool noise_label_seen = false;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(csv_field_count(line), columns) << line;
    noise_label_seen = noise_label_seen || line.find(",\"ideal <5,5,0>\",") != std::string::npos;
  }
  EXPECT_EQ(rows, results.size());
  EXPECT_TRUE(noise_label_seen);
}

}  // namespace
}  // namespace laserslam

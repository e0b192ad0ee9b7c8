// Runtime of the headslam pipeline per scan (issue 5: "with 100 particles, in a benchmark"): the
// first 20 s of the simulated corridor-open walk (200 scans, measurements generated beforehand so
// that the simulator's ray casting is not timed), projection + step odometry + RBPF, one thread.
//   build/release/bench/headslam_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <vector>

#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

// Replays measurements recorded from the simulator.
class Replay : public MeasurementSource {
 public:
  explicit Replay(const std::vector<Measurement>& measurements) : measurements_(&measurements) {}
  std::optional<Measurement> next() override {
    if (next_ >= measurements_->size()) return std::nullopt;
    return (*measurements_)[next_++];
  }
  std::string name() const override { return "corridor-open"; }

 private:
  const std::vector<Measurement>* measurements_;
  std::size_t next_ = 0;
};

const std::vector<Measurement>& walk() {
  static const std::vector<Measurement> measurements = [] {
    ScenarioRun run = make_scenario(scenario_defaults("corridor-open"));
    std::vector<Measurement> all;
    const double end_s = run.simulation->start_time_s() + 20.0;
    while (auto m = run.simulation->next()) {
      if (timestamp_of(*m) > end_s) break;
      all.push_back(std::move(*m));
    }
    return all;
  }();
  return measurements;
}

void headslam_per_scan(benchmark::State& state, bool paper) {
  HeadSlamOptions options = paper ? headslam_paper_options() : headslam_laserslam_options();
  options.slam.particles = static_cast<std::size_t>(state.range(0));
  options.slam.threads = 1;
  std::size_t scans = 0;
  for (auto _ : state) {
    Replay replay(walk());
    const HeadSlamResult result = run_headslam({&replay}, options);
    scans += result.statistics.scans;
    benchmark::DoNotOptimize(result.trajectory.back());
  }
  // Per CPU second (Google Benchmark's rates); ms per scan = 1000 / scans_per_s.
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
  state.counters["ms_per_scan"] =
      benchmark::Counter(static_cast<double>(scans) / 1000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void paper_settings(benchmark::State& state) { headslam_per_scan(state, true); }
void laserslam_defaults(benchmark::State& state) { headslam_per_scan(state, false); }

BENCHMARK(paper_settings)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(laserslam_defaults)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace laserslam

BENCHMARK_MAIN();

// Options YAML (io/options_yaml, io/yaml_file) and --set key=value: the file read into the
// options of `slam`, `eval`, `headslam` and `sim` (then validate() for `eval` and `sim`: the other
// two live in pipelines, which this target does not build), then its first lines as --set
// assignments.
#include "laserslam/io/options_yaml.h"

#include "fuzz/support/fuzz_support.h"
#include "laserslam/eval/eval_job.h"
#include "laserslam/pipelines/helmet/headslam_job.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "laserslam/sim/scenario_options.h"

namespace laserslam::fuzz {
namespace {

template <typename Options, bool kValidate>
void load(const std::filesystem::path& path) {
  parse_or_reject<Accept::kOptions>([&] {
    Options options;
    load_options_file(path, options);
    if constexpr (kValidate) options.validate();
  });
}

// The first lines as --set assignments, each a YAML document of its own: into one struct only
// (the template code is the same for every options struct), to keep an execution cheap.
template <typename Options>
void set_lines(std::string_view text) {
  std::size_t start = 0;
  for (int line = 0; line < 8 && start < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    parse_or_reject<Accept::kOptions>([&] {
      Options options;
      set_option(options, text.substr(start, end - start));
    });
    start = end + 1;
  }
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "configs")) {
    if (entry.path().extension() == ".yaml") {
      seeds.add(entry.path().filename().string(), read_bytes(entry.path()));
    }
  }
  seeds.add("slam_defaults.yaml", options_to_yaml(SlamJobOptions{}));
  seeds.add("eval_defaults.yaml", options_to_yaml(EvalJobOptions{}));
  seeds.add("headslam_defaults.yaml", options_to_yaml(HeadSlamOptions{}));
  seeds.add("sim_defaults.yaml", options_to_yaml(ScenarioOptions{}));
  seeds.add("set_lines",
            "slam.particles=30\nmap_export.margin_cells=4\nrelations.skip_missing=true\n");
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto path = fuzz::write_input("options.yaml", text);
  fuzz::load<SlamJobOptions, false>(path);
  fuzz::load<EvalJobOptions, true>(path);
  fuzz::load<HeadSlamOptions, false>(path);
  fuzz::load<ScenarioOptions, true>(path);
  fuzz::set_lines<SlamJobOptions>(text);
  return 0;
}

// report.html pages read back by `laserslam report DIR1 DIR2 ...` (report/report_html): the
// data block is found and parsed, and the runs it holds are put on a new page as the command
// does (renamed, regrouped).
#include "fuzz/support/fuzz_support.h"
#include "laserslam/report/report_html.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  RunReport run;
  run.title = "slam </script> seed";
  run.command = "slam";
  run.frame = "log t0=1.000000";
  run.trajectories.push_back(
      {"estimate", TrajectoryRole::kEstimate, {{1.0, Pose2(0, 0, 0)}, {2.0, Pose2(1, 0, 0.5)}}});
  run.metrics.set("scans", 2);
  run.events.push_back({"loop_closure", 2.0, Pose2(1, 0, 0), Pose2(1.1, 0, 0), "", 0.3, false});
  write_report_html(seeds.path("report.html").parent_path(), run);  // writes report.html
  seeds.add("runs-not-objects.html",
            R"(<script type="application/json" id="laserslam-data">{"runs": [1, "x"]}</script>)");
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  laserslam::fuzz::parse_input_file("report.html", data, size, [](const auto& path) {
    std::vector<nlohmann::json> runs = laserslam::read_report_runs(path);
    for (nlohmann::json& run : runs) {
      run["title"] = "run (" + run.value("title", std::string("run")) + ")";
      run["frame"] = "";
    }
    (void)laserslam::report_page("fuzz", runs);
  });
  return 0;
}

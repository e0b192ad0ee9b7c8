#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/matching/matchable_map.h"
#include "laserslam/slam/graph/graph_slam.h"
#include "laserslam/slam/graph/local_slam.h"
#include "laserslam/slam/graph/scans_on_nodes.h"
#include "laserslam/slam/rbpf.h"
#include "laserslam/slam/scan_stream.h"

namespace laserslam {

// The two ways `laserslam slam` estimates (Sec. "Two ways to run it" of docs/slam.md): the
// particle filter with the graph back end behind it, or the graph method's scan-to-submap front
// end and the same back end, without particles.
enum class SlamMethod { kFilter, kGraph };
inline std::array<std::pair<SlamMethod, std::string_view>, 2> enum_names(SlamMethod) {
  return {{{SlamMethod::kFilter, "filter"}, {SlamMethod::kGraph, "graph"}}};
}

ScanMapOptions scan_map_options(const RbpfOptions& slam);

// What an estimator made of the log: one pose per scan, the scans the map is built from, and
// the graph, when there was one.
struct SlamEstimate {
  Trajectory trajectory;               // one pose per scan (base frame)
  Trajectory front_end;                // the same before the back end
  Trajectory odometry;                 // the odometry of each scan, empty without odometry
  std::vector<std::size_t> map_scans;  // scans the map is built from (updates, or nodes)
  std::optional<Pose2> last_odometry;  // at the last scan (what a resumed run continues from)
  std::string laser;
  std::size_t scans = 0;
  std::size_t scans_without_odometry = 0;
  std::size_t other_laser_scans = 0;
  std::optional<RbpfStatistics> filter;
  std::unique_ptr<GraphSlam> graph;
  std::optional<MatchableMap> filter_map;  // the best particle's map
};

struct SlamEstimatorSetup {
  const RbpfOptions* slam = nullptr;
  const LocalSlamOptions* local_slam = nullptr;
  const GraphSlamOptions* back_end = nullptr;
  bool back_end_enabled = true;
  std::string laser;
  RbpfStart start;  // the filter's start (resuming)
  ProgressCallback progress;
  // Called with the filter after every scan (a live page's frames, --serve); empty: nothing.
  std::function<void(const Rbpf& filter, double timestamp_s)> after_filter_scan;
  // Called by the graph method after every scan with the graph and where the scans lie on its
  // nodes (the newest last); empty: nothing.
  std::function<void(const GraphSlam& graph, const ScansOnNodes& scans)> after_graph_scan;
};

// The particle filter over the log, then (when enabled) its best particle's path through the
// graph back end, which reads the log again.
SlamEstimate run_filter_estimate(const SourceOpener& open, SlamEstimatorSetup setup);
// The graph method: front end and back end in one pass.
SlamEstimate run_graph_estimate(const SourceOpener& open, const SlamEstimatorSetup& setup);

}  // namespace laserslam

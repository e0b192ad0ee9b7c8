#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "laserslam/common/progress.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/outputs/loop_closure_mark.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/pipelines/slam/slam_state.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/rbpf.h"
#include "laserslam/slam/scan_stream.h"
#include "laserslam/slam/slam_estimators.h"
#include "laserslam/slam/slam_refinement.h"

namespace laserslam {

class LiveFeed;  // report/live_feed.h: a live page's feed (--serve), after every scan

struct SlamJobOptions {
  SlamMethod method = SlamMethod::kGraph;
  // The particle filter (`filter`), and the map and scan matcher options of both methods.
  RbpfOptions slam;
  LocalSlamOptions local_slam;  // the graph method's front end
  bool back_end_enabled = true;
  GraphSlamOptions back_end;  // the loop-closing graph behind either front end
  RefinementOptions refinement;
  MapExportOptions map_export;
  RunRecordingOptions run_mcap;
  // The laser the map is built from (FLASER, RLASER, a ROS topic); empty: the first one seen.
  std::string laser_sensor;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("method", method);
    v("slam", slam);
    v("local_slam", local_slam);
    v("back_end_enabled", back_end_enabled);
    v("back_end", back_end);
    v("refinement", refinement);
    v("map_export", map_export);
    v("run_mcap", run_mcap);
    v("laser_sensor", laser_sensor);
  }
  void validate() const;
};

struct SlamJobResult {
  // One pose per scan (a resumed run's earlier scans first): refined, or the best particle's.
  Trajectory trajectory;
  Trajectory filter_trajectory;  // this run's front end (best particle, or local poses)
  Trajectory odometry;           // the odometry of this run's scans, as read
  SlamState state;               // what --resume continues from (map, pose, trajectory)
  RbpfStatistics statistics;     // the filter's (method filter)
  GraphSlamStatistics graph;     // the back end's
  std::vector<LoopClosureEvent> loop_closures;
  std::size_t scans = 0;                            // of this run
  std::vector<LoopClosureMark> loop_closure_marks;  // the back end's, for report.html
  Metrics metrics;
};

// source → (identity preprocessing) → odometry (scan's own, else the latest ODOM message) or
// none → Rbpf → refinement (re-reads the log through `open`). `resume`: continue from a saved
// state. Throws InputError when the log holds no scan of the laser, has no odometry in
// odometry mode, or the state does not fit the options.
SlamJobResult run_slam_job(const SourceOpener& open, const SlamJobOptions& options,
                           const std::optional<SlamState>& resume = std::nullopt,
                           const ProgressCallback& progress = {}, LiveFeed* live = nullptr);

// map.pgm/yaml/png, trajectory.tum, filter_trajectory.tum, neff.csv, state.lss, metrics.json
// and, when `open` is given, corrected.log (CARMEN, the log with its scans at the corrected
// poses).
void write_slam_job_outputs(const std::filesystem::path& directory, const SlamJobResult& result,
                            const SlamJobOptions& options, const SourceOpener& open = {});

}  // namespace laserslam

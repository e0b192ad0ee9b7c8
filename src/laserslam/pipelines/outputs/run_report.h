#pragma once

#include <string>
#include <vector>

#include "laserslam/grid/map_export.h"
#include "laserslam/pipelines/outputs/loop_closure_mark.h"
#include "laserslam/report/report_data.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

// Pieces every job's report is made of (job_reports.h puts them together per job).

// The grid as map.pgm shows it (raster_for() with the export options).
ReportMap grid_report_map(const OccupancyGrid& grid, const MapExportOptions& options);

// Runs of one log (or one simulated task) share a map frame: the frame key names the first
// scan's time stamp, which two runs of the same log share.
std::string log_frame(const std::string& kind, const Trajectory& trajectory);

// The effective sample size per update as the time line, and every resampling as an event.
ReportSeries neff_timeline(const RbpfStatistics& statistics);
std::vector<ReportEvent> resampling_events(const RbpfStatistics& statistics);

// Every loop closure as an event of kind "loop_closure" (node pose, matched pose, weight,
// accepted or down-weighted).
std::vector<ReportEvent> loop_closure_events(const std::vector<LoopClosureMark>& closures);
// A time line for a run without a filter (no N_eff): the loop closures over time, one line of
// the closures' match scores.
ReportSeries loop_closure_timeline(const std::vector<LoopClosureMark>& closures);

// Position error of each trajectory against `truth` over time (poses matched by time stamp,
// within 1 ms); a trajectory with no matched pose is left out.
ReportSeries position_error_series(const std::vector<ReportTrajectory>& trajectories,
                                   const Trajectory& truth);

// "0.123 m"
std::string format_metres(double value_m);

}  // namespace laserslam

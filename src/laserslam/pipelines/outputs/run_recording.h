#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/io/ros2_message_writer.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/known_pose_mapper.h"

namespace laserslam {

// The run.mcap every mapping command writes beside its PNGs (`run_mcap` in their options).
struct RunRecordingOptions {
  bool enabled = true;
  // During a run longer than this (log time), /map also gets the map as it had grown every
  // this many seconds of the log, so that Foxglove shows it being built; 0: the final map only.
  double map_snapshot_interval_s = 60.0;
  // Each snapshot is a whole grid: at most this many, so that run.mcap stays a bounded
  // multiple of the map's size however long the log (a run longer than max + 1 intervals
  // spaces them at its duration / (max + 1)). 0: the final map only.
  std::size_t max_map_snapshots = 60;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("map_snapshot_interval_s", map_snapshot_interval_s);
    v("max_map_snapshots", max_map_snapshots);
  }
  void validate() const;
};

// The grid as nav_msgs/OccupancyGrid over the raster map.pgm shows (raster_for: the observed
// cells plus the margin, same width, height and origin): unknown cells -1, known ones their
// occupancy probability in percent (0..100).
OccupancyGridMessage occupancy_grid_message(const OccupancyGrid& grid,
                                            const MapExportOptions& options, double stamp_s);

// Which pose a mapping command's trajectory gives: the robot base's (slam) or the laser's (map).
enum class TrajectoryFrame { kBase, kLaser };

// What a run hands to its run.mcap.
struct RunOutline {
  const Trajectory& trajectory;  // on /trajectory and as tf map → base_link at every scan
  TrajectoryFrame frame = TrajectoryFrame::kBase;
  const OccupancyGrid& map;  // the final map, last on /map
  MapExportOptions map_export;
  // How the map was built from the scans at the trajectory's poses (the scans at whose stamp
  // the trajectory has a pose, inserted with these options), for the snapshots: they replay
  // that construction. Absent (maps built from other data: headslam's and lawn's 3D-projected
  // scans, localize's fixed map): the final map only.
  std::optional<KnownPoseMapperOptions> snapshot_mapper;
};

// Writes run.mcap while the log is read again, so that the run opens in Foxglove as it is: the
// log's measurements (Ros2LogWriter: scans on /scan, odometry, IMU, GPS, ...), tf map →
// base_link at each scan from the trajectory, map snapshots on /map (RunRecordingOptions), and
// at finish() the trajectory as nav_msgs/msg/Path on /trajectory and the final map on /map.
// Written atomically: nothing is left at `path` unless finish() is reached.
class RunRecorder {
 public:
  RunRecorder(const std::filesystem::path& path, const RunOutline& outline,
              const RunRecordingOptions& options);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // The log's measurements, in time order.
  void write(const Measurement& measurement);
  void finish();
  std::size_t map_snapshots() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// RunRecorder over logs read again, merged by time stamp (ties: the log listed first); does
// nothing when the options disable run.mcap. Returns the number of map snapshots written.
std::size_t write_run_mcap(const std::filesystem::path& path,
                           const std::vector<MeasurementSource*>& logs, const RunOutline& outline,
                           const RunRecordingOptions& options = {});

}  // namespace laserslam

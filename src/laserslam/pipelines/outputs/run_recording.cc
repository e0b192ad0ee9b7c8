#include "laserslam/pipelines/outputs/run_recording.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/ros2_log_writer.h"

namespace laserslam {

void RunRecordingOptions::validate() const {
  require_non_negative(map_snapshot_interval_s, "map_snapshot_interval_s");
}

OccupancyGridMessage occupancy_grid_message(const OccupancyGrid& grid,
                                            const MapExportOptions& options, double stamp_s) {
  const MapRaster raster = raster_for(grid, options);
  OccupancyGridMessage message;
  message.stamp_s = stamp_s;
  message.resolution_m = static_cast<float>(raster.resolution_m);
  message.width = static_cast<std::uint32_t>(raster.width);
  message.height = static_cast<std::uint32_t>(raster.height);
  const Eigen::Vector2d origin = raster.origin_m();
  message.origin = Pose2(origin.x(), origin.y(), 0.0);
  message.data.reserve(static_cast<std::size_t>(raster.width) * raster.height);
  // Row-major from the lower-left cell (nav_msgs/OccupancyGrid), i.e. image rows bottom-up.
  for (int y = raster.height - 1; y >= 0; --y) {
    for (int x = 0; x < raster.width; ++x) {
      const Cell cell = raster.cell_at_pixel(x, y);
      message.data.push_back(grid.is_known(cell) ? static_cast<std::int8_t>(
                                                       std::lround(100.0 * grid.probability(cell)))
                                                 : std::int8_t{-1});
    }
  }
  return message;
}

namespace {

// A snapshot is stamped with the scan after which it was taken; poses match scans to 1 µs.
constexpr double kStampTolerance_s = 1e-6;

// The map as it grows along the trajectory: each scan at whose stamp the trajectory has a pose
// is inserted there (the trajectory and the log are both in time order, so one cursor finds
// them), and every interval of log time the grid goes out as a snapshot.
class MapSnapshots {
 public:
  MapSnapshots(const RunOutline& outline, double interval_s, std::size_t limit)
      : outline_(outline),
        mapper_(*outline.snapshot_mapper),
        interval_s_(interval_s),
        limit_(limit) {}

  // The snapshot to write after this scan, if its time has come.
  std::optional<OccupancyGridMessage> add(const LaserScan& scan) {
    const Trajectory& trajectory = outline_.trajectory;
    while (next_pose_ < trajectory.size() &&
           trajectory[next_pose_].timestamp_s < scan.timestamp_s - kStampTolerance_s) {
      ++next_pose_;
    }
    if (next_pose_ == trajectory.size() ||
        trajectory[next_pose_].timestamp_s > scan.timestamp_s + kStampTolerance_s) {
      return std::nullopt;  // another laser's scan, or one the run did not use
    }
    const Pose2& pose = trajectory[next_pose_++].pose;
    mapper_.insert(scan,
                   outline_.frame == TrajectoryFrame::kBase ? pose * scan.laser_offset : pose);
    if (!next_snapshot_s_) next_snapshot_s_ = scan.timestamp_s + interval_s_;
    if (scan.timestamp_s < *next_snapshot_s_ || count_ == limit_) return std::nullopt;
    while (*next_snapshot_s_ <= scan.timestamp_s) *next_snapshot_s_ += interval_s_;
    ++count_;
    return occupancy_grid_message(mapper_.grid(), outline_.map_export, scan.timestamp_s);
  }
  std::size_t count() const { return count_; }

 private:
  const RunOutline& outline_;
  KnownPoseMapper mapper_;
  double interval_s_;
  std::size_t limit_;
  std::size_t next_pose_ = 0;
  std::optional<double> next_snapshot_s_;
  std::size_t count_ = 0;
};

// The snapshot interval for this run, or nullopt when it gets the final map only: a run no
// longer than the interval, snapshots switched off, or a map the scans cannot replay. A run
// longer than max_map_snapshots + 1 intervals gets its snapshots at duration / (max + 1): the
// last of them a whole interval before the end, where the final map follows.
std::optional<double> snapshot_interval_s(const RunOutline& outline,
                                          const RunRecordingOptions& options) {
  const Trajectory& trajectory = outline.trajectory;
  if (trajectory.empty() || !outline.snapshot_mapper || options.max_map_snapshots == 0 ||
      options.map_snapshot_interval_s <= 0.0) {
    return std::nullopt;
  }
  const double duration_s = trajectory.back().timestamp_s - trajectory.front().timestamp_s;
  if (duration_s <= options.map_snapshot_interval_s) return std::nullopt;
  return std::max(options.map_snapshot_interval_s,
                  duration_s / (static_cast<double>(options.max_map_snapshots) + 1.0));
}

}  // namespace

struct RunRecorder::State {
  State(const std::filesystem::path& path, const RunOutline& run_outline)
      : file(path), outline(run_outline), writer(file.stream()), out(writer) {}

  AtomicFile file;
  RunOutline outline;
  mcap::Writer writer;
  Ros2LogWriter out;
  std::optional<MapSnapshots> snapshots;
  double last_stamp_s = 0.0;
};

RunRecorder::RunRecorder(const std::filesystem::path& path, const RunOutline& outline,
                         const RunRecordingOptions& options) {
  options.validate();
  state_ = std::make_unique<State>(path, outline);
  if (!outline.trajectory.empty()) state_->last_stamp_s = outline.trajectory.back().timestamp_s;
  if (const auto interval_s = snapshot_interval_s(outline, options)) {
    state_->snapshots.emplace(state_->outline, *interval_s, options.max_map_snapshots);
  }
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::write(const Measurement& measurement) {
  State& s = *state_;
  const auto* scan = std::get_if<LaserScan>(&measurement);
  if (scan != nullptr) {
    if (const auto pose = pose_at(s.outline.trajectory, scan->timestamp_s)) {
      const Pose2 base =
          s.outline.frame == TrajectoryFrame::kBase ? *pose : *pose * scan->laser_offset.inverse();
      s.out.write_transforms({{scan->timestamp_s, "map", "base_link", isometry_of(base)}});
    }
  }
  s.last_stamp_s = std::max(s.last_stamp_s, timestamp_of(measurement));
  s.out.write(measurement);
  if (scan != nullptr && s.snapshots) {
    if (auto snapshot = s.snapshots->add(*scan)) s.out.write_map(*snapshot);
  }
}

void RunRecorder::finish() {
  State& s = *state_;
  s.out.write_path(s.last_stamp_s, s.outline.trajectory);
  s.out.write_map(occupancy_grid_message(s.outline.map, s.outline.map_export, s.last_stamp_s));
  s.writer.finish();
  s.file.commit();
}

std::size_t RunRecorder::map_snapshots() const {
  return state_->snapshots ? state_->snapshots->count() : 0;
}

std::size_t write_run_mcap(const std::filesystem::path& path,
                           const std::vector<MeasurementSource*>& logs, const RunOutline& outline,
                           const RunRecordingOptions& options) {
  if (!options.enabled) return 0;
  RunRecorder recorder(path, outline, options);
  std::vector<std::optional<Measurement>> heads;
  heads.reserve(logs.size());
  for (MeasurementSource* log : logs) heads.push_back(log->next());
  while (true) {
    std::size_t next = heads.size();
    for (std::size_t i = 0; i < heads.size(); ++i) {
      if (heads[i] &&
          (next == heads.size() || timestamp_of(*heads[i]) < timestamp_of(*heads[next]))) {
        next = i;
      }
    }
    if (next == heads.size()) break;
    recorder.write(*heads[next]);
    heads[next] = logs[next]->next();
  }
  recorder.finish();
  return recorder.map_snapshots();
}

}  // namespace laserslam

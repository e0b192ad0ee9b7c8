#include "laserslam/slam/slam_estimators.h"

#include "laserslam/common/error.h"
#include "laserslam/slam/graph/scans_on_nodes.h"

namespace laserslam {
namespace {

void report(const ProgressCallback& progress, std::size_t scans, const MeasurementSource& source) {
  if (progress && scans % 16 == 0) progress({scans, 0, source.fraction_consumed()});
}

// The filter's path (one pose per scan, in order) through the graph back end: the log is read
// again and the front end matches every scan against its submaps, the filter's path standing
// for the odometry; the scans that moved far enough become nodes. The path is a prediction, not
// a set of constraints: taken as they were (until stop 22) a filter's jumps (a particle snapping
// onto a misaligned part of its own map) stayed in the graph, which then closed no loop of a
// one-particle filter on CSAIL or Intel raw (relation errors 1.91 and 0.40 m; now 0.037, 0.022).
void run_back_end_behind_filter(const SourceOpener& open, const SlamEstimatorSetup& setup,
                                const std::optional<OccupancyGrid>& resumed_grid,
                                SlamEstimate& estimate) {
  const ScanMapOptions map = scan_map_options(*setup.slam);
  LocalSlam front_end(*setup.local_slam, map, MotionSource::kOdometry);
  if (resumed_grid && !estimate.front_end.empty()) {
    const Pose2& first = estimate.front_end.front().pose;
    front_end.resume({first, first, &*resumed_grid});
  }
  estimate.graph = std::make_unique<GraphSlam>(*setup.back_end, map);
  const auto source = open();
  ScanStream stream(*source, estimate.laser, setup.slam->motion_source == MotionSource::kOdometry);
  ScansOnNodes scans;
  std::size_t index = 0;
  while (auto item = stream.next()) {
    if (index >= estimate.front_end.size() ||
        item->scan->timestamp_s != estimate.front_end[index].timestamp_s) {
      throw InputError(source->name(), 0, estimate.laser, "log changed while it was being mapped");
    }
    LocalScan local = front_end.add_scan(*item->scan, estimate.front_end[index].pose);
    if (local.node) estimate.graph->add_node(std::move(*local.node));
    scans.add(item->scan->timestamp_s, local, estimate.graph->node_count());
    ++index;
  }
  estimate.graph->finish();
  estimate.trajectory = scans.resolve(*estimate.graph);
  estimate.map_scans = scans.node_scans();
}

}  // namespace

ScanMapOptions scan_map_options(const RbpfOptions& slam) {
  return {slam.grid,           slam.range_data, slam.sensor_model,
          slam.distance_field, slam.points,     slam.matcher};
}

SlamEstimate run_filter_estimate(const SourceOpener& open, SlamEstimatorSetup setup) {
  const bool with_odometry = setup.slam->motion_source == MotionSource::kOdometry;
  // The back end starts from the resumed map too; the filter takes its own start (moved).
  const std::optional<OccupancyGrid> resumed_grid =
      setup.back_end_enabled ? setup.start.grid : std::nullopt;
  Rbpf filter(*setup.slam, std::move(setup.start));
  SlamEstimate estimate;
  {
    const auto source = open();
    ScanStream stream(*source, setup.laser, with_odometry);
    while (auto item = stream.next()) {
      filter.add_scan(*item->scan, item->odometry);
      if (setup.after_filter_scan) setup.after_filter_scan(filter, item->scan->timestamp_s);
      if (item->odometry && with_odometry) {
        estimate.odometry.push_back({item->scan->timestamp_s, *item->odometry});
      }
      report(setup.progress, filter.statistics().scans, *source);
    }
    estimate.laser = stream.laser();
    estimate.scans_without_odometry = stream.scans_without_odometry();
    estimate.other_laser_scans = stream.other_laser_scans();
  }
  estimate.scans = filter.statistics().scans;
  if (estimate.scans == 0) return estimate;
  estimate.filter = filter.statistics();
  estimate.front_end = filter.trajectory();
  estimate.trajectory = estimate.front_end;
  estimate.last_odometry = filter.last_odometry();
  for (const NeffSample& update : filter.statistics().neff) {
    estimate.map_scans.push_back(update.scan);
  }
  estimate.filter_map.emplace(filter.best().grid, filter.best().field);
  if (setup.back_end_enabled) run_back_end_behind_filter(open, setup, resumed_grid, estimate);
  return estimate;
}

SlamEstimate run_graph_estimate(const SourceOpener& open, const SlamEstimatorSetup& setup) {
  const bool with_odometry = setup.slam->motion_source == MotionSource::kOdometry;
  const ScanMapOptions map = scan_map_options(*setup.slam);
  LocalSlam front_end(*setup.local_slam, map, setup.slam->motion_source);
  if (setup.start.pose) {
    front_end.resume(
        {*setup.start.pose, setup.start.odometry, setup.start.grid ? &*setup.start.grid : nullptr});
  }
  SlamEstimate estimate;
  estimate.graph = std::make_unique<GraphSlam>(*setup.back_end, map);
  ScansOnNodes scans;
  const auto source = open();
  ScanStream stream(*source, setup.laser, with_odometry);
  while (auto item = stream.next()) {
    LocalScan local = front_end.add_scan(*item->scan, item->odometry);
    estimate.front_end.push_back({item->scan->timestamp_s, local.local_pose});
    if (local.node) estimate.graph->add_node(std::move(*local.node));
    scans.add(item->scan->timestamp_s, local, estimate.graph->node_count());
    if (setup.after_graph_scan) setup.after_graph_scan(*estimate.graph, scans);
    if (with_odometry && item->odometry) {
      estimate.odometry.push_back({item->scan->timestamp_s, *item->odometry});
      estimate.last_odometry = item->odometry;
    }
    report(setup.progress, front_end.scans(), *source);
  }
  estimate.laser = stream.laser();
  estimate.scans_without_odometry = stream.scans_without_odometry();
  estimate.other_laser_scans = stream.other_laser_scans();
  estimate.scans = front_end.scans();
  if (estimate.scans == 0) return estimate;
  estimate.graph->finish();
  estimate.trajectory = scans.resolve(*estimate.graph);
  estimate.map_scans = scans.node_scans();
  return estimate;
}

}  // namespace laserslam

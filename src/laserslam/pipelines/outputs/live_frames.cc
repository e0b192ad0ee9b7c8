#include "laserslam/pipelines/outputs/live_frames.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/stopwatch.h"
#include "laserslam/pipelines/outputs/loop_closure_mark.h"
#include "laserslam/pipelines/outputs/run_report.h"

namespace laserslam {
namespace {

// x, y and weight of each particle (RBPF and FastSLAM particles both have pose and log_weight).
template <typename Particles>
std::vector<Eigen::Vector3d> particle_points(const Particles& particles) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(particles.size());
  for (const auto& particle : particles) {
    points.emplace_back(particle.pose.x(), particle.pose.y(), std::exp(particle.log_weight));
  }
  return points;
}

}  // namespace

void RbpfLivePublisher::publish(LiveFeed& feed, const Rbpf& filter, double timestamp_s,
                                const MapExportOptions& map_export) {
  const Particle& best = filter.best();
  const std::optional<Pose2> odometry = filter.last_odometry();
  if (filter.statistics().updates != updates_ || !odometry_at_update_) {
    updates_ = filter.statistics().updates;
    odometry_at_update_ = odometry;
  }
  const Pose2 pose = odometry && odometry_at_update_
                         ? best.pose * Pose2::between(*odometry_at_update_, *odometry)
                         : best.pose;
  feed.record_pose({timestamp_s, pose});
  if (!feed.due()) return;
  LiveFrame frame;
  frame.timestamp_s = timestamp_s;
  frame.pose = pose;
  frame.particles = particle_points(filter.particles());
  frame.map = std::make_shared<const OccupancyGrid>(best.grid);
  frame.map_export = map_export;
  feed.offer(std::move(frame));
}

GraphLivePublisher::GraphLivePublisher(GraphLiveOptions options, Clock clock)
    : options_(options), clock_(std::move(clock)) {}

double GraphLivePublisher::now_s() const {
  if (clock_) return clock_();
  return steady_seconds();
}

void GraphLivePublisher::rebuild(const GraphSlam& graph) {
  const double start_s = now_s();
  grid_ = graph.build_map();
  inserted_nodes_ = graph.node_count();
  solutions_ = graph.statistics().optimizations;
  trajectory_moved_ = true;
  ++rebuilds_;
  const double end_s = now_s();
  next_rebuild_s_ = end_s + std::max(options_.rebuild_min_period_s,
                                     (end_s - start_s) / options_.rebuild_max_share);
}

void GraphLivePublisher::publish(LiveFeed& feed, const GraphSlam& graph, const ScansOnNodes& scans,
                                 const MapExportOptions& map_export) {
  const StampedPose2 pose = scans.latest(graph);
  feed.record_pose(pose);
  if (!feed.watched()) grid_.reset();  // no page: the map waits for one, which gets it rebuilt
  if (feed.watched() &&
      (!grid_ || (graph.statistics().optimizations != solutions_ && now_s() >= next_rebuild_s_))) {
    rebuild(graph);
  }
  for (; grid_ && inserted_nodes_ < graph.node_count(); ++inserted_nodes_) {
    graph.insert_node_scan(inserted_nodes_, *grid_);
  }
  if (!feed.due()) return;
  LiveFrame frame;
  frame.timestamp_s = pose.timestamp_s;
  frame.pose = pose.pose;
  if (!grid_) {  // the pose only
    feed.offer(std::move(frame));
    return;
  }
  frame.map = std::make_shared<const OccupancyGrid>(*grid_);
  frame.map_export = map_export;
  if (trajectory_moved_) {
    frame.poses = scans.resolve(graph);
    frame.replaces_poses = true;
  }
  const bool closures_new = graph.loop_closures().size() != closures_sent_;
  if (trajectory_moved_ || closures_new) {
    frame.loop_closures = loop_closure_events(loop_closure_marks(graph));
  }
  if (feed.offer(std::move(frame))) {
    trajectory_moved_ = false;
    closures_sent_ = graph.loop_closures().size();
  }
}

void publish_fastslam(LiveFeed& feed, const FastSlam& filter, const Pose2& estimate,
                      double timestamp_s, const std::vector<Eigen::Vector2d>& plan,
                      const OccupancyGrid& map) {
  feed.record_pose({timestamp_s, estimate});
  if (!feed.due()) return;
  LiveFrame frame;
  frame.timestamp_s = timestamp_s;
  frame.pose = estimate;
  frame.particles = particle_points(filter.particles());
  for (const LandmarkEstimate& landmark : filter.best_landmarks()) {
    frame.landmarks.push_back(landmark.mean);
  }
  frame.path = plan;
  frame.map = std::make_shared<const OccupancyGrid>(map);
  feed.offer(std::move(frame));
}

LiveFrame final_frame(const Trajectory& trajectory, const OccupancyGrid& map,
                      const MapExportOptions& map_export) {
  LiveFrame frame;
  if (!trajectory.empty()) {
    frame.timestamp_s = trajectory.back().timestamp_s;
    frame.pose = trajectory.back().pose;
  }
  frame.poses = trajectory;  // the job's result replaces what the page drew while it ran
  frame.replaces_poses = true;
  frame.map = std::make_shared<const OccupancyGrid>(map);
  frame.map_export = map_export;
  return frame;
}

}  // namespace laserslam

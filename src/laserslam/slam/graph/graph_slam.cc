#include "laserslam/slam/graph/graph_slam.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <list>
#include <map>

#include "laserslam/common/stopwatch.h"
#include "laserslam/common/validate.h"
#include "laserslam/grid/scan_inserter.h"

namespace laserslam {
namespace {

Eigen::Matrix3d diagonal_information(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(1.0 / (sigma_m * sigma_m), 1.0 / (sigma_m * sigma_m),
                         1.0 / (sigma_rad * sigma_rad))
      .asDiagonal();
}

// One search of a node in a submap.
struct SearchPair {
  std::size_t node = 0;
  std::size_t submap = 0;
  Pose2 local_guess;  // the node in the submap's local frame, as the graph estimates it
  SearchWindow window;
};

}  // namespace

double drift_path_m(double node_path_m, double submap_path_m, const std::vector<PathTie>& ties) {
  double path = std::abs(node_path_m - submap_path_m);
  for (const PathTie& tie : ties) {
    if (tie.node_path_m > node_path_m) continue;
    path =
        std::min(path, node_path_m - tie.node_path_m + std::abs(tie.submap_path_m - submap_path_m));
  }
  return path;
}

void GraphSlamOptions::validate() const {
  validate_nested(loop_closure, "loop_closure");
  require(optimize_every_n_nodes >= 1, "optimize_every_n_nodes", "must be >= 1");
  require_positive(intra_submap_information_scale, "intra_submap_information_scale");
  require_positive(intra_submap_floor_sigma_m, "intra_submap_floor_sigma_m");
  require_positive(intra_submap_floor_sigma_rad, "intra_submap_floor_sigma_rad");
  require_positive(intra_submap_loss_scale, "intra_submap_loss_scale");
  validate_nested(odometry, "odometry");
  require_in_range(solve.max_iterations, 1, 1000, "solve_iterations");
  require_in_range(final_iterations, 1, 1000, "final_iterations");
  require(threads <= 1024, "threads", "must be at most 1024");
}

// What a background job works on: a copy of the graph as it stood when it started.
struct GraphSlam::Job {
  std::vector<std::shared_ptr<const LocalNode>> nodes;
  std::vector<SubmapRecord> submaps;
  std::vector<SubmapConstraint> submap_constraints;
  std::vector<NodeConstraint> node_constraints;
  GraphPoses poses;
  std::vector<double> path_m;
  std::vector<PathTie> ties;
  std::vector<std::size_t> search_nodes;
  int iterations = 10;
};

struct GraphSlam::JobResult {
  GraphSolution solution;
  std::vector<SubmapConstraint> closures;  // taken by this job
  std::size_t searches = 0;
  std::size_t matches = 0;
  double search_s = 0.0;
  double optimization_s = 0.0;
};

struct GraphSlam::Running {
  std::future<JobResult> result;
};

// Searches and solves; owns what lives from one job to the next (the closures waiting for
// corroboration, the precomputation stacks). Jobs run one at a time.
class GraphSlam::Worker {
 public:
  Worker(const GraphSlamOptions& options, const ScanMapOptions& map)
      : options_(options),
        matcher_(map.matcher),
        filter_(options.loop_closure),
        arena_(options.threads == 0 ? tbb::task_arena::automatic
                                    : static_cast<int>(options.threads)) {}

  JobResult run(const Job& job) {
    JobResult result;
    const auto search_start = std::chrono::steady_clock::now();
    std::vector<LoopClosureMatch> matches = search(job, result);
    const LoopClosureFilter::Estimate estimate{&job.poses.nodes, &job.poses.submaps, &job.path_m};
    for (const LoopClosureMatch& match : filter_.filter(matches, estimate)) {
      SubmapConstraint constraint;
      constraint.submap = match.submap;
      constraint.node = match.node;
      constraint.relative = match.relative;
      constraint.information = match.information;
      constraint.kind = SubmapConstraint::Kind::kLoopClosure;
      constraint.kernel = {options_.loop_closure.loss, options_.loop_closure.loss_scale};
      constraint.score = match.match_score;
      result.closures.push_back(constraint);
    }
    result.search_s = seconds_since(search_start);
    const auto solve_start = std::chrono::steady_clock::now();
    std::vector<SubmapConstraint> constraints = job.submap_constraints;
    constraints.insert(constraints.end(), result.closures.begin(), result.closures.end());
    PoseGraphSolveOptions solve = options_.solve;
    solve.max_iterations = job.iterations;
    result.solution = solve_graph(job.poses, constraints, job.node_constraints, solve);
    result.optimization_s = seconds_since(solve_start);
    return result;
  }

 private:
  std::vector<SearchPair> pairs(const Job& job) const {
    const LoopClosureOptions& o = options_.loop_closure;
    std::vector<SearchPair> pairs;
    for (const std::size_t j : job.search_nodes) {
      const Pose2& node = job.poses.nodes[j];
      std::vector<std::pair<double, std::size_t>> near;
      for (std::size_t s = 0; s < job.submaps.size(); ++s) {
        const SubmapRecord& record = job.submaps[s];
        if (!record.submap->finished() || record.last_node + o.local_window_nodes >= j) continue;
        // How near the node passes the submap's own nodes (a submap may be long and bent).
        double distance = 1e300;
        for (const std::size_t member : record.submap->nodes()) {
          distance = std::min(distance,
                              (job.poses.nodes[member].translation() - node.translation()).norm());
        }
        if (distance <= o.max_candidate_distance_m) near.emplace_back(distance, s);
      }
      std::sort(near.begin(), near.end());
      if (near.size() > o.max_candidates_per_node) near.resize(o.max_candidates_per_node);
      for (const auto& [distance, s] : near) {
        // The node can have drifted from the submap by what the front end gathers over the path
        // between them, the shortest through a closure already taken (a tie to a recent submap
        // does not shorten the way back to an old one).
        const double path =
            drift_path_m(job.path_m[j], job.path_m[job.submaps[s].last_node], job.ties);
        const Pose2 relative = Pose2::between(job.poses.submaps[s], node);
        pairs.push_back({j, s, job.submaps[s].submap->local_pose() * relative,
                         o.window_after(std::max(path, 0.0))});
      }
    }
    return pairs;
  }

  // The precomputation stack of every submap the pairs need, from the cache or built now.
  std::map<std::size_t, std::shared_ptr<const PrecomputationStack>> stacks(
      const Job& job, const std::vector<SearchPair>& pairs) {
    std::map<std::size_t, std::shared_ptr<const PrecomputationStack>> needed;
    for (const SearchPair& pair : pairs) needed[pair.submap] = nullptr;
    std::vector<std::size_t> missing;
    for (auto& [submap_id, stack] : needed) {
      const std::size_t id = submap_id;
      const auto cached = std::find_if(cache_.begin(), cache_.end(),
                                       [id](const auto& entry) { return entry.first == id; });
      if (cached != cache_.end()) {
        stack = cached->second;
        cache_.splice(cache_.begin(), cache_, cached);
      } else {
        missing.push_back(id);
      }
    }
    std::vector<std::shared_ptr<const PrecomputationStack>> built(missing.size());
    const LoopClosureOptions& o = options_.loop_closure;
    arena_.execute([&] {
      tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t k) {
        const Submap& submap = *job.submaps[missing[k]].submap;
        const auto bounds = submap.grid().known_bounds();
        if (!bounds) return;
        built[k] = std::make_shared<const PrecomputationStack>(
            submap.grid(), submap.field(), bounds->first, bounds->second,
            PrecomputationOptions{o.branch_and_bound_depth, o.likelihood_sigma_m, o.unknown_score});
      });
    });
    for (std::size_t k = 0; k < missing.size(); ++k) {
      needed[missing[k]] = built[k];
      cache_.emplace_front(missing[k], built[k]);
    }
    while (cache_.size() > o.cached_submaps) cache_.pop_back();
    return needed;
  }

  std::vector<LoopClosureMatch> search(const Job& job, JobResult& result) {
    const std::vector<SearchPair> todo = pairs(job);
    const auto needed = stacks(job, todo);
    std::vector<std::optional<LoopClosureMatch>> found(todo.size());
    arena_.execute([&] {
      tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t k) {
        const SearchPair& pair = todo[k];
        const auto& stack = needed.at(pair.submap);
        if (!stack) return;
        found[k] = match_in_submap(job.nodes[pair.node]->points, pair.local_guess, pair.window,
                                   *job.submaps[pair.submap].submap, *stack, matcher_,
                                   options_.loop_closure);
        if (found[k]) found[k]->node = pair.node;
      });
    });
    std::vector<LoopClosureMatch> matches;
    for (const auto& match : found) {
      if (match) matches.push_back(*match);
    }
    result.searches = todo.size();
    result.matches = matches.size();
    return matches;
  }

  GraphSlamOptions options_;
  ScanMatcher matcher_;
  LoopClosureFilter filter_;
  tbb::task_arena arena_;
  std::list<std::pair<std::size_t, std::shared_ptr<const PrecomputationStack>>> cache_;
};

GraphSlam::GraphSlam(const GraphSlamOptions& options, const ScanMapOptions& map)
    : options_(options),
      map_(map),
      inserter_(map.sensor_model),
      odometry_(options.odometry),
      worker_(std::make_unique<Worker>(options, map)) {
  options_.validate();
}

GraphSlam::~GraphSlam() {
  if (running_) running_->result.wait();
}

Pose2 GraphSlam::to_global(const Pose2& local) const { return local_to_global_ * local; }

void GraphSlam::add_submaps(const LocalNode& node) {
  const Eigen::Matrix3d floor = diagonal_information(options_.intra_submap_floor_sigma_m,
                                                     options_.intra_submap_floor_sigma_rad);
  const Eigen::Matrix3d matched = options_.intra_submap_information_scale *
                                  information_in_body_frame(node.information, node.local_pose);
  for (const auto& submap : node.submaps.inserted_into) {
    if (submap->id() >= submaps_.size()) {
      submaps_.push_back({submap, node.index});
      poses_.submaps.push_back(to_global(submap->local_pose()));
    }
    submaps_[submap->id()].last_node = node.index;
    SubmapConstraint constraint;
    constraint.submap = submap->id();
    constraint.node = node.index;
    constraint.relative = Pose2::between(submap->local_pose(), node.local_pose);
    constraint.information = matched + floor;
    constraint.kernel = {options_.intra_submap_loss, options_.intra_submap_loss_scale};
    submap_constraints_.push_back(constraint);
  }
}

void GraphSlam::add_node(LocalNode node) {
  const std::size_t index = nodes_.size();
  node.index = index;
  auto shared = std::make_shared<const LocalNode>(std::move(node));
  nodes_.push_back(shared);
  const LocalNode& added = *shared;
  poses_.nodes.push_back(to_global(added.local_pose));
  path_m_.push_back(index == 0 ? 0.0
                               : path_m_.back() + (added.local_pose.translation() -
                                                   nodes_[index - 1]->local_pose.translation())
                                                      .norm());
  add_submaps(added);
  if (index > 0) {
    const LocalNode& previous = *nodes_[index - 1];
    const Pose2 motion = added.odometry && previous.odometry
                             ? Pose2::between(*previous.odometry, *added.odometry)
                             : Pose2::between(previous.local_pose, added.local_pose);
    const Eigen::Vector3d sigma = odometry_.sigmas(motion);
    node_constraints_.push_back(
        {index - 1, index, motion, sigma.cwiseAbs2().cwiseInverse().asDiagonal()});
  }
  if (options_.loop_closure.enabled && index % options_.loop_closure.search_every_nth_node == 0) {
    unsearched_.push_back(index);
  }
  ++statistics_.nodes;
  if (nodes_.size() % options_.optimize_every_n_nodes != 0) return;
  // The job started K nodes ago is applied now, whether it finished early or not.
  if (running_) apply(running_->result.get());
  running_.reset();
  Job job = make_job(std::move(unsearched_));
  unsearched_.clear();
  if (!options_.background) {
    apply(worker_->run(job));
    return;
  }
  running_ = std::make_unique<Running>();
  running_->result = std::async(std::launch::async, [worker = worker_.get(), job = std::move(job)] {
    return worker->run(job);
  });
}

GraphSlam::Job GraphSlam::make_job(std::vector<std::size_t> search_nodes) const {
  Job job;
  job.nodes = nodes_;
  job.submaps = submaps_;
  job.submap_constraints = submap_constraints_;
  job.node_constraints = node_constraints_;
  job.poses = poses_;
  job.path_m = path_m_;
  job.ties = ties_;
  job.search_nodes = std::move(search_nodes);
  job.iterations = options_.solve.max_iterations;
  return job;
}

void GraphSlam::apply(JobResult result) {
  const GraphPoses& solved = result.solution.poses;
  for (const SubmapConstraint& closure : result.closures) {
    submap_constraints_.push_back(closure);
    closures_.push_back({closure.node, closure.submap, nodes_[closure.node]->timestamp_s,
                         closure.relative, closure.score, 1.0});
    ties_.push_back({path_m_[closure.node], path_m_[submaps_[closure.submap].last_node]});
  }
  for (std::size_t i = 0; i < result.solution.loop_weights.size() && i < closures_.size(); ++i) {
    closures_[i].weight = result.solution.loop_weights[i];
  }
  // Submaps and nodes added since the job started follow the newest submap it solved.
  if (!solved.submaps.empty()) {
    const std::size_t anchor = solved.submaps.size() - 1;
    local_to_global_ = solved.submaps[anchor] * submaps_[anchor].submap->local_pose().inverse();
  }
  for (std::size_t i = 0; i < poses_.nodes.size(); ++i) {
    poses_.nodes[i] = i < solved.nodes.size() ? solved.nodes[i] : to_global(nodes_[i]->local_pose);
  }
  for (std::size_t s = 0; s < poses_.submaps.size(); ++s) {
    poses_.submaps[s] =
        s < solved.submaps.size() ? solved.submaps[s] : to_global(submaps_[s].submap->local_pose());
  }
  ++statistics_.optimizations;
  statistics_.closure_searches += result.searches;
  statistics_.closure_matches += result.matches;
  statistics_.closures_taken += result.closures.size();
  statistics_.search_s += result.search_s;
  statistics_.optimization_s += result.optimization_s;
  statistics_.submaps = submaps_.size();
}

void GraphSlam::finish() {
  if (running_) apply(running_->result.get());
  running_.reset();
  if (nodes_.empty()) return;
  Job job = make_job(std::move(unsearched_));
  unsearched_.clear();
  job.iterations = options_.final_iterations;
  apply(worker_->run(job));
}

OccupancyGrid GraphSlam::build_map() const {
  OccupancyGrid grid(map_.grid);
  for (std::size_t i = 0; i < nodes_.size(); ++i) insert_node_scan(i, grid);
  return grid;
}

void GraphSlam::insert_node_scan(std::size_t node, OccupancyGrid& grid) const {
  const LaserScan& scan = nodes_[node]->scan;
  inserter_.insert(make_range_data(scan, poses_.nodes[node] * scan.laser_offset, map_.range_data),
                   grid);
}

}  // namespace laserslam

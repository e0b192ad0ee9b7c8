#include "laserslam/slam/rbpf.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"
#include "laserslam/slam/resampling.h"

namespace laserslam {
namespace {

constexpr std::uint64_t kStreamsPerUpdate = std::uint64_t{1} << 24U;
constexpr std::uint64_t kResamplingStream = kStreamsPerUpdate - 1;
constexpr std::uint64_t kInitialStream = std::uint64_t{1} << 62U;

ScanMatcherOptions tracking_options(const RbpfOptions& options) {
  ScanMatcherOptions tracking = options.matcher;
  const bool odometry = options.motion_source == MotionSource::kOdometry;
  tracking.search_linear_window_m =
      odometry ? options.tracking_linear_window_m : options.no_odometry_linear_window_m;
  tracking.search_angular_window_rad =
      odometry ? options.tracking_angular_window_rad : options.no_odometry_angular_window_rad;
  return tracking;
}

const RbpfOptions& validated(const RbpfOptions& options) {
  options.validate();
  return options;
}

}  // namespace

void RbpfOptions::validate() const {
  require_in_range<std::size_t>(particles, 1, 100000, "particles");
  require_in_range(resample_threshold, 0.0, 1.0, "resample_threshold");
  require(threads <= 1024, "threads", "must be at most 1024");
  require_non_negative(tracking_linear_window_m, "tracking_linear_window_m");
  require_in_range(tracking_angular_window_rad, 0.0, 3.15, "tracking_angular_window_rad");
  require_non_negative(no_odometry_linear_window_m, "no_odometry_linear_window_m");
  require_in_range(no_odometry_angular_window_rad, 0.0, 3.15, "no_odometry_angular_window_rad");
  validate_nested(grid, "grid");
  validate_nested(range_data, "range_data");
  validate_nested(sensor_model, "sensor_model");
  validate_nested(distance_field, "distance_field");
  validate_nested(points, "points");
  validate_nested(matcher, "matcher");
  validate_nested(motion, "motion");
  validate_nested(update, "update");
  validate_nested(proposal, "proposal");
  require(distance_field.max_distance_m >= 2.0 * matcher.sigma_m * matcher.coarse_sigma_factor,
          "distance_field.max_distance_m",
          "must be at least 2 · matcher.sigma_m · matcher.coarse_sigma_factor, or the coarse "
          "pass sees a flat field");
}

Rbpf::Rbpf(const RbpfOptions& options, RbpfStart start)
    : options_(validated(options)),
      matcher_(options.matcher),
      tracking_matcher_(tracking_options(options)),
      motion_model_(options.motion),
      proposal_(options.proposal, matcher_),
      inserter_(options.sensor_model),
      policy_(options.update),
      arena_(options.threads == 0
                 ? std::make_unique<tbb::task_arena>()
                 : std::make_unique<tbb::task_arena>(static_cast<int>(options.threads))),
      start_(std::move(start)) {
  if (start_.grid && start_.grid->resolution_m() != options_.grid.resolution_m) {
    throw ConfigError("grid.resolution_m", "differs from the resolution of the starting map");
  }
  if (start_.fixed_map && !start_.grid) {
    throw ConfigError("grid", "localization needs a map");
  }
}

Rbpf::~Rbpf() = default;

template <typename Body>
void Rbpf::for_each_particle(Body&& body) {
  arena_->execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles_.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                      });
  });
}

std::size_t Rbpf::best_index() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].log_score > particles_[best].log_score) best = i;
  }
  return best;
}

void Rbpf::create_particles(const Pose2& pose) {
  const OccupancyGrid grid = start_.grid ? *start_.grid : OccupancyGrid(options_.grid);
  const DistanceField field =
      start_.grid ? DistanceField::from_grid(grid, options_.distance_field)
                  : DistanceField(options_.grid.resolution_m, options_.distance_field);
  particles_.assign(options_.particles, Particle(grid, field));
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& particle = particles_[i];
    particle.pose = pose;
    if (start_.initial_sigma != Eigen::Vector3d::Zero()) {
      Rng rng = make_rng(options_.seed, kInitialStream + i);
      particle.pose =
          sample_gaussian(pose, start_.initial_sigma.cwiseAbs2().asDiagonal().toDenseMatrix(), rng);
    }
    particle.log_weight = -std::log(static_cast<double>(particles_.size()));
  }
}

void Rbpf::insert(Particle& particle, const LaserScan& scan,
                  const std::vector<float>& normals) const {
  const Pose2 laser_pose = particle.pose * scan.laser_offset;
  const RangeData data = make_range_data(scan, laser_pose, options_.range_data);
  const InsertionChanges changes = inserter_.insert_tracking(
      data, particle.grid, particle.field.occupied_value(), particle.field.free_value());
  std::vector<float> map_normals(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    map_normals[i] = static_cast<float>(normals[i] + laser_pose.theta());
  }
  particle.field.update(changes, data.hits, map_normals);
}

std::vector<Eigen::Vector2d> Rbpf::matchable(const std::vector<Eigen::Vector2d>& points,
                                             const OccupancyGrid& grid, const Pose2& pose) const {
  if (!options_.match_observed_only) return points;
  std::vector<Eigen::Vector2d> observed;
  observed.reserve(points.size());
  for (const Eigen::Vector2d& point : points) {
    if (grid.is_known(grid.cell_of(pose * point))) observed.push_back(point);
  }
  return observed;
}

Pose2 Rbpf::track(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& predicted) {
  const ScanMatch match =
      tracking_matcher_.match(best().field, matchable(points, best().grid, predicted), predicted);
  const bool trusted = match.valid && match.score >= options_.proposal.min_match_score;
  if (trusted) ++statistics_.tracked_scans;
  const Pose2 pose = trusted ? match.pose : predicted;
  tracked_.observe({scan.timestamp_s, pose});
  return pose;
}

bool Rbpf::add_scan(const LaserScan& scan, const std::optional<Pose2>& odometry) {
  const std::vector<Eigen::Vector2d> points = scan_points(scan, options_.points);
  const bool with_odometry = options_.motion_source == MotionSource::kOdometry;
  ++statistics_.scans;
  if (particles_.empty()) {
    const Pose2 pose = start_.pose.value_or(with_odometry && odometry ? *odometry : Pose2());
    create_particles(pose);
    tracked_.observe({scan.timestamp_s, pose});
    if (!start_.grid) {
      // A fresh map: the first scan is the map. Inserted once and shared by every particle.
      policy_.should_update(Pose2(), scan.timestamp_s);
      insert(particles_.front(), scan, hit_normal_angles(scan, options_.range_data));
      particles_.front().history = std::make_shared<TrajectoryNode>(0, pose, nullptr);
      std::fill(particles_.begin() + 1, particles_.end(), particles_.front());
      last_odometry_ = with_odometry ? odometry.value_or(pose) : pose;
      update_odometry_ = last_odometry_;
      scans_.push_back({scan.timestamp_s, 0, Pose2()});
      statistics_.updates = 1;
      statistics_.neff.push_back(
          {0, scan.timestamp_s, static_cast<double>(particles_.size()), false});
      return true;
    }
    // Resuming: motion continues from the saved odometry; this first scan is an update.
    last_odometry_ = with_odometry ? start_.odometry.value_or(odometry.value_or(pose)) : pose;
    update_odometry_ = last_odometry_;
  }
  // Predict from odometry (or constant velocity), then track against the best map.
  const Pose2 reading_odometry = with_odometry ? odometry.value_or(*last_odometry_) : Pose2();
  const Pose2 step = with_odometry ? Pose2::between(*last_odometry_, reading_odometry)
                                   : tracked_.step(scan.timestamp_s);
  const Pose2 tracked = track(scan, points, tracked_.last()->pose * step);
  // Without odometry the tracked poses are the odometry.
  const Pose2 reading = with_odometry ? reading_odometry : tracked;
  const Pose2 since_previous = Pose2::between(*last_odometry_, reading);
  last_odometry_ = reading;
  const Pose2 matched_motion = Pose2::between(best().pose, tracked);
  if (policy_.should_update(since_previous, scan.timestamp_s)) {
    update(scan, points, Pose2::between(*update_odometry_, reading), matched_motion);
    update_odometry_ = reading;
    // Re-anchor tracking on the (new) best particle, whose map the next scans are matched
    // against; the previous tracked pose moves with it so that the velocity is kept.
    tracked_.reanchor(best().pose);
    if (!with_odometry) last_odometry_ = update_odometry_ = best().pose;
    scans_.push_back({scan.timestamp_s, statistics_.updates - 1, Pose2()});
    return true;
  }
  const Pose2 offset = (options_.refine_between_updates || !with_odometry)
                           ? matched_motion
                           : Pose2::between(*update_odometry_, reading);
  scans_.push_back({scan.timestamp_s, statistics_.updates - 1, offset});
  return false;
}

void Rbpf::update(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& motion, const Pose2& matched_motion) {
  const std::size_t ordinal = statistics_.updates;
  std::vector<ProposalDraw> draws(particles_.size());
  for_each_particle([&](std::size_t i) {
    Rng rng = make_rng(options_.seed, ordinal * kStreamsPerUpdate + i);
    const Particle& particle = particles_[i];
    const PoseGaussian prior = motion_model_.predict(particle.pose, motion);
    // Each particle's match starts where tracking found the scan, relative to the particle.
    const Pose2 guess = particle.pose * matched_motion;
    draws[i] = proposal_.draw(particle.field, matchable(points, particle.grid, guess),
                              particle.pose, prior, motion, motion_model_, guess, rng);
  });
  double max_log_weight = -1e300;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& particle = particles_[i];
    particle.pose = draws[i].pose;
    particle.log_weight += draws[i].log_weight;
    particle.log_score += draws[i].log_weight;
    max_log_weight = std::max(max_log_weight, particle.log_weight);
    ++statistics_.proposals;
    if (!draws[i].from_scan_match) ++statistics_.fallback_proposals;
    if (draws[i].match.degenerate_directions > 0) ++statistics_.degenerate_matches;
  }
  // Normalise and measure the effective sample size N_eff = 1 / Σ w² (Grisetti et al. 2007,
  // Sec. V: resample only when it falls below the threshold).
  double sum = 0.0;
  for (const Particle& particle : particles_) sum += std::exp(particle.log_weight - max_log_weight);
  std::vector<double> weights(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& particle = particles_[i];
    particle.log_weight = particle.log_weight - max_log_weight - std::log(sum);
    weights[i] = std::exp(particle.log_weight);
  }
  const double neff = effective_sample_size(weights);
  const bool resampling =
      neff < options_.resample_threshold * static_cast<double>(particles_.size());
  if (resampling) resample(weights);
  statistics_.neff.push_back({statistics_.scans - 1, scan.timestamp_s, neff, resampling});
  // Maps are updated after resampling, so that dropped particles cost nothing.
  const std::vector<float> normals = hit_normal_angles(scan, options_.range_data);
  for_each_particle([&](std::size_t i) {
    Particle& particle = particles_[i];
    if (!start_.fixed_map) insert(particle, scan, normals);
    particle.history = std::make_shared<TrajectoryNode>(ordinal, particle.pose, particle.history);
  });
  ++statistics_.updates;
}

void Rbpf::resample(const std::vector<double>& weights) {
  Rng rng = make_rng(options_.seed, statistics_.updates * kStreamsPerUpdate + kResamplingStream);
  std::vector<Particle> selected;
  selected.reserve(particles_.size());
  // Copies share every map tile and the path (copy-on-write): no map is copied here.
  for (const std::size_t index : low_variance_resample(weights, rng)) {
    selected.push_back(particles_[index]);
    selected.back().log_weight = -std::log(static_cast<double>(particles_.size()));
  }
  particles_ = std::move(selected);
  ++statistics_.resamplings;
}

Trajectory Rbpf::trajectory() const {
  Trajectory trajectory;
  if (particles_.empty()) return trajectory;
  std::vector<Pose2> nodes(statistics_.updates);
  for (const TrajectoryNode* node = best().history.get(); node != nullptr;
       node = node->parent.get()) {
    nodes[node->update] = node->pose;
  }
  trajectory.reserve(scans_.size());
  for (const ScanRecord& record : scans_) {
    trajectory.push_back({record.timestamp_s, nodes[record.update] * record.offset});
  }
  return trajectory;
}

}  // namespace laserslam

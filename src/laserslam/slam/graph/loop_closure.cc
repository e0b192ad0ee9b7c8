#include "laserslam/slam/graph/loop_closure.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/slam/graph/graph_constraints.h"

namespace laserslam {

void LoopClosureOptions::validate() const {
  require_positive(max_candidate_distance_m, "max_candidate_distance_m");
  require(search_every_nth_node >= 1, "search_every_nth_node", "must be >= 1");
  require_in_range(branch_and_bound_depth, 1, 12, "branch_and_bound_depth");
  require_positive(likelihood_sigma_m, "likelihood_sigma_m");
  require_in_range(unknown_score, 0.0, 1.0, "unknown_score");
  require_in_range(min_overlap, 0.0, 1.0, "min_overlap");
  require_non_negative(linear_window_floor_m, "linear_window_floor_m");
  require_non_negative(linear_window_per_m, "linear_window_per_m");
  require(linear_window_max_m >= linear_window_floor_m, "linear_window_max_m",
          "must be at least linear_window_floor_m");
  require_non_negative(angular_window_floor_rad, "angular_window_floor_rad");
  require_non_negative(angular_window_per_m, "angular_window_per_m");
  require(angular_window_max_rad >= angular_window_floor_rad, "angular_window_max_rad",
          "must be at least angular_window_floor_rad");
  require_in_range(min_search_score, 0.0, 1.0, "min_search_score");
  require_in_range(min_match_score, 0.0, 1.0, "min_match_score");
  require_in_range(edge_penalty, 0.0, 1.0, "edge_penalty");
  require_in_range(ambiguity_ratio, 0.0, 1.0, "ambiguity_ratio");
  require_non_negative(ambiguity_radius_m, "ambiguity_radius_m");
  require_non_negative(ambiguity_radius_rad, "ambiguity_radius_rad");
  require_non_negative(agree_translation_m, "agree_translation_m");
  require_non_negative(agree_rotation_rad, "agree_rotation_rad");
  require_non_negative(consistency_translation_m, "consistency_translation_m");
  require_non_negative(consistency_per_m, "consistency_per_m");
  require_non_negative(consistency_rotation_rad, "consistency_rotation_rad");
  require_positive(information_scale, "information_scale");
  require_positive(loss_scale, "loss_scale");
  require(cached_submaps >= 1, "cached_submaps", "must be >= 1");
}

SearchWindow LoopClosureOptions::window_after(double path_since_tied_m) const {
  return {std::min(linear_window_max_m,
                   linear_window_floor_m + linear_window_per_m * path_since_tied_m),
          std::min(angular_window_max_rad,
                   angular_window_floor_rad + angular_window_per_m * path_since_tied_m)};
}

namespace {

struct ObservedScore {
  double score = 0.0;    // mean end-point likelihood over the points in observed cells
  double overlap = 0.0;  // share of the points in observed cells
};

ObservedScore observed_score(const Submap& submap, const std::vector<Eigen::Vector2d>& points,
                             const Pose2& pose, const ScanMatcher& matcher) {
  const double sigma = matcher.options().sigma_m;
  double sum = 0.0;
  std::size_t observed = 0;
  for (const Eigen::Vector2d& point : points) {
    const Eigen::Vector2d p = pose * point;
    if (!submap.grid().is_known(submap.grid().cell_of(p))) continue;
    const double d = submap.field().sample_surface(p).distance_m;
    sum += std::exp(-0.5 * d * d / (sigma * sigma));
    ++observed;
  }
  if (observed == 0) return {};
  return {sum / static_cast<double>(observed),
          static_cast<double>(observed) / static_cast<double>(points.size())};
}

}  // namespace

std::optional<LoopClosureMatch> match_in_submap(const std::vector<Eigen::Vector2d>& points,
                                                const Pose2& local_guess,
                                                const SearchWindow& window, const Submap& submap,
                                                const PrecomputationStack& stack,
                                                const ScanMatcher& matcher,
                                                const LoopClosureOptions& options) {
  BranchAndBoundOptions search;
  search.min_score = options.min_search_score;
  search.edge_penalty = options.edge_penalty;
  const DiscreteScans scans = discretize_scans(stack, points, local_guess, window);
  const std::optional<BranchAndBoundMatch> found = branch_and_bound_search(stack, scans, search);
  if (!found) return std::nullopt;
  const ScanMatch refined = matcher.match(submap.field(), points, found->pose, SearchWindow{});
  if (!refined.valid) return std::nullopt;
  const ObservedScore observed = observed_score(submap, points, refined.pose, matcher);
  if (observed.overlap < options.min_overlap || observed.score < options.min_match_score) {
    return std::nullopt;
  }
  // The rival search last: it costs most (a lower bar than the match's, so more of the tree
  // stays), and a match the cheaper checks drop needs none.
  if (options.ambiguity_ratio < 1.0) {
    BranchAndBoundOptions rival;
    rival.min_score =
        options.unknown_score + options.ambiguity_ratio * (found->score - options.unknown_score);
    rival.excluded_pose = found->pose;
    rival.excluded_radius_m = options.ambiguity_radius_m;
    rival.excluded_radius_rad = options.ambiguity_radius_rad;
    rival.any_above_min_score = true;
    if (branch_and_bound_search(stack, scans, rival)) return std::nullopt;
  }
  LoopClosureMatch match;
  match.submap = submap.id();
  match.relative = Pose2::between(submap.local_pose(), refined.pose);
  match.information = options.information_scale *
                      information_in_body_frame(refined.constrained_information, refined.pose);
  match.search_score = found->score;
  match.match_score = observed.score;
  match.overlap = observed.overlap;
  return match;
}

bool LoopClosureFilter::agrees_with_graph(const LoopClosureMatch& match,
                                          const Estimate& estimate) const {
  const Pose2 measured = (*estimate.submaps)[match.submap] * match.relative;
  const Pose2 current = (*estimate.nodes)[match.node];
  return (measured.translation() - current.translation()).norm() <= options_.agree_translation_m &&
         std::abs(normalize_angle(measured.theta() - current.theta())) <=
             options_.agree_rotation_rad;
}

bool LoopClosureFilter::consistent(const LoopClosureMatch& a, const LoopClosureMatch& b,
                                   const Estimate& estimate) const {
  // Both matches right means the relative pose of their nodes they imply is the one the front
  // end measured (Olson 2009's pairwise consistency).
  const Pose2 measured_a = (*estimate.submaps)[a.submap] * a.relative;
  const Pose2 measured_b = (*estimate.submaps)[b.submap] * b.relative;
  const Pose2 implied = Pose2::between(measured_a, measured_b);
  const Pose2 tracked = Pose2::between((*estimate.nodes)[a.node], (*estimate.nodes)[b.node]);
  const Pose2 difference = Pose2::between(tracked, implied);
  const double path = std::abs((*estimate.path_m)[b.node] - (*estimate.path_m)[a.node]);
  return difference.translation().norm() <=
             options_.consistency_translation_m + options_.consistency_per_m * path &&
         std::abs(difference.theta()) <= options_.consistency_rotation_rad;
}

std::vector<LoopClosureMatch> LoopClosureFilter::filter(
    const std::vector<LoopClosureMatch>& matches, const Estimate& estimate) {
  std::vector<LoopClosureMatch> taken;
  for (const LoopClosureMatch& match : matches) {
    while (!pending_.empty() && pending_.front().node + options_.pending_nodes < match.node) {
      pending_.pop_front();
    }
    if (agrees_with_graph(match, estimate)) {
      taken.push_back(match);
      continue;
    }
    std::vector<std::size_t> support;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (pending_[i].node != match.node && consistent(pending_[i], match, estimate)) {
        support.push_back(i);
      }
    }
    if (support.size() < options_.corroborating_matches) {
      pending_.push_back(match);
      continue;
    }
    for (const std::size_t i : support) taken.push_back(pending_[i]);
    taken.push_back(match);
    for (auto i = support.rbegin(); i != support.rend(); ++i) {
      pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(*i));
    }
  }
  return taken;
}

}  // namespace laserslam

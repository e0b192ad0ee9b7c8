#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/matching/distance_field.h"
#include "laserslam/matching/search_window.h"

namespace laserslam {

struct ScanMatcherOptions {
  // End-point model (Thrun et al., "Probabilistic Robotics", eq. 6.33): a beam end point lies
  // N(0, sigma²) from the nearest obstacle, mixed with a uniform part of relative weight
  // outlier_weight (people, glass, unmapped space). GMapping: sigma (matching) and lsigma.
  double sigma_m = 0.05;
  double outlier_weight = 0.1;
  // Coarse-to-fine: a first refinement with the kernel widened by this factor (wider basin),
  // then the fine one. 1 disables the coarse pass.
  double coarse_sigma_factor = 3.0;
  int max_iterations = 15;  // per pass (GMapping: iterations)
  // Exhaustive correlative search (Olson 2009) on the cell lattice before refinement, over
  // ±window around the initial guess; 0 disables it (the default with odometry).
  double search_linear_window_m = 0.0;
  double search_angular_window_rad = 0.0;
  // A direction of the pose is degenerate (a corridor along its axis, a round room in
  // rotation) when its information is below this fraction of the best constrained one.
  double degeneracy_ratio = 0.01;
  std::size_t min_points = 10;  // fewer points: no match

  template <typename Visitor>
  void visit(Visitor& v) {
    v("sigma_m", sigma_m);
    v("outlier_weight", outlier_weight);
    v("coarse_sigma_factor", coarse_sigma_factor);
    v("max_iterations", max_iterations);
    v("search_linear_window_m", search_linear_window_m);
    v("search_angular_window_rad", search_angular_window_rad);
    v("degeneracy_ratio", degeneracy_ratio);
    v("min_points", min_points);
  }
  void validate() const;
};

struct ScanMatch {
  bool valid = false;  // false: too few points, the pose is the initial guess
  Pose2 pose;
  // Information (Gauss-Newton Hessian of the negative log-likelihood) and its inverse at the
  // pose, in (x, y, theta). Degenerate directions have next to no information, so their
  // variance is huge rather than the pose sliding along them.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // The information without its degenerate directions: what the scan really says (the rest is
  // wall-quantisation noise that a corridor would otherwise pass off as a constraint).
  Eigen::Matrix3d constrained_information = Eigen::Matrix3d::Zero();
  int degenerate_directions = 0;
  double log_likelihood = 0.0;  // sum over points of log(exp(-d²/2σ²) + outlier_weight)
  double score = 0.0;           // mean of exp(-d²/2σ²) over points, in [0, 1]
  std::size_t points = 0;
  int iterations = 0;
};

// Aligns scan points (base frame) with a distance field: optional correlative search, then
// Gauss-Newton on the robust end-point likelihood (iteratively reweighted, Fitzgibbon 2003),
// coarse then fine, with bilinear interpolation for sub-cell accuracy. Steps are restricted to
// the well-constrained directions (Zhang et al. 2016, "On degeneracy of optimization-based
// state estimation problems"), so a featureless corridor leaves the pose where the prior put it
// along the corridor and reports the direction in the covariance.
class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options = {});
  const ScanMatcherOptions& options() const { return options_; }

  // Searches the options' window around `initial`, then refines.
  ScanMatch match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& initial) const;
  // The same with another search window (a window of zero: refinement alone).
  ScanMatch match(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& initial, const SearchWindow& window) const;
  // The best pose of the correlative search window (the initial guess when it is empty).
  Pose2 search(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
               const Pose2& initial, const SearchWindow& window) const;
  SearchWindow window() const {
    return {options_.search_linear_window_m, options_.search_angular_window_rad};
  }
  // Sum over points of log(exp(-d²/2σ²) + outlier_weight) at `pose`.
  double log_likelihood(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& pose) const;

 private:
  struct Linearization {
    double cost = 0.0;  // negative log-likelihood
    double score = 0.0;
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  };
  // The per-point terms of one kernel width as functions of the distance d, tabulated (the
  // exp/log pair would otherwise dominate the matcher's time): cost rho(d) = -log(e + w),
  // IRLS weight rho'(d) / d and e = exp(-d²/2σ²).
  struct KernelTable {
    double step_m = 0.0;
    double inverse_step = 0.0;
    std::vector<double> cost;
    std::vector<double> weight;
    std::vector<double> likelihood;
    bool surface = false;  // distances to wall surfaces (fine) or between cell centres (coarse)
    KernelTable(double sigma_m, double outlier_weight, bool to_surfaces);
    static double at(const std::vector<double>& row, double index) {
      const auto i = static_cast<std::size_t>(index);
      if (i + 1 >= row.size()) return row.back();
      const double fraction = index - static_cast<double>(i);
      return row[i] + fraction * (row[i + 1] - row[i]);
    }
  };
  Linearization linearize(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                          const Eigen::Vector3d& pose, const KernelTable& table) const;
  double cost(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
              const Eigen::Vector3d& pose, const KernelTable& table) const;
  int refine(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
             Eigen::Vector3d& pose, const KernelTable& table, double rotation_scale_m,
             double tolerance_m) const;

  ScanMatcherOptions options_;
  KernelTable fine_;
  KernelTable coarse_;
};

}  // namespace laserslam

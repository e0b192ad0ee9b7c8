#include "laserslam/slam/pose_graph.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

Eigen::Matrix2d rotation(double theta) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// The tutorial's error of a relative constraint, e = t2v(z⁻¹ (x_i⁻¹ x_j)) written out, with
// its Jacobians A = de/dx_i, B = de/dx_j.
struct RelativeTerms {
  Eigen::Vector3d error;
  Eigen::Matrix3d a;
  Eigen::Matrix3d b;
};

RelativeTerms relative_terms(const Pose2& xi, const Pose2& xj, const Pose2& z) {
  const Eigen::Matrix2d ri_t = rotation(xi.theta()).transpose();
  const Eigen::Matrix2d rz_t = rotation(z.theta()).transpose();
  Eigen::Matrix2d dri_t;  // d R_i^T / d theta_i
  const double c = std::cos(xi.theta());
  const double s = std::sin(xi.theta());
  dri_t << -s, c, -c, -s;
  const Eigen::Vector2d dt = xj.translation() - xi.translation();
  RelativeTerms terms;
  terms.error.head<2>() = rz_t * (ri_t * dt - z.translation());
  terms.error.z() = normalize_angle(xj.theta() - xi.theta() - z.theta());
  terms.a.setZero();
  terms.a.topLeftCorner<2, 2>() = -rz_t * ri_t;
  terms.a.topRightCorner<2, 1>() = rz_t * dri_t * dt;
  terms.a(2, 2) = -1.0;
  terms.b.setZero();
  terms.b.topLeftCorner<2, 2>() = rz_t * ri_t;
  terms.b(2, 2) = 1.0;
  return terms;
}

Eigen::Vector3d absolute_error(const Pose2& x, const Pose2& z) {
  Eigen::Vector3d e;
  e.head<2>() = rotation(z.theta()).transpose() * (x.translation() - z.translation());
  e.z() = normalize_angle(x.theta() - z.theta());
  return e;
}

Pose2 moved(const Pose2& pose, const Eigen::Vector3d& step) {
  return {pose.x() + step.x(), pose.y() + step.y(), pose.theta() + step.z()};
}

}  // namespace

double RobustKernel::cost(double s) const {
  const double k2 = scale * scale;
  switch (loss) {
    case RobustLoss::kNone:
      return s;
    case RobustLoss::kHuber:
      return s <= k2 ? s : 2.0 * scale * std::sqrt(s) - k2;
    case RobustLoss::kCauchy:
      return k2 * std::log1p(s / k2);
    case RobustLoss::kDcs:
      // ∫ weight: s up to Φ, then 3Φ − 4Φ² / (Φ + s) (continuous, bounded by 3Φ).
      return s <= k2 ? s : 3.0 * k2 - 4.0 * k2 * k2 / (k2 + s);
  }
  return s;
}

double RobustKernel::weight(double s) const {
  const double k2 = scale * scale;
  switch (loss) {
    case RobustLoss::kNone:
      return 1.0;
    case RobustLoss::kHuber:
      return s <= k2 ? 1.0 : scale / std::sqrt(s);
    case RobustLoss::kCauchy:
      return 1.0 / (1.0 + s / k2);
    case RobustLoss::kDcs: {
      const double switch_value = std::min(1.0, 2.0 * k2 / (k2 + s));
      return switch_value * switch_value;
    }
  }
  return 1.0;
}

// The normal equations' sparse structure for one graph: H's pattern (that of the triplets
// linearize() makes, always in the same order), where each triplet's value goes, and the
// solver's symbolic factorisation of the damped H. Filling the values in triplet order, the
// first assigned and the rest added, sums each entry exactly as setFromTriplets does, so the
// matrix, and every step, is the same bit for bit.
struct PoseGraph::Assembly {
  Eigen::SparseMatrix<double> h;
  Eigen::SparseMatrix<double> damped;
  std::vector<Eigen::Index> slots;
  std::vector<bool> first;
  std::vector<Eigen::Index> diagonal;  // −1 where H has no entry (set by coeffRef instead)
  bool full_diagonal = true;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;

  Assembly(Eigen::Index n, const std::vector<Eigen::Triplet<double>>& triplets)
      : h(n, n), slots(triplets.size()), first(triplets.size()), diagonal(n, -1) {
    h.setFromTriplets(triplets.begin(), triplets.end());
    std::vector<bool> seen(static_cast<std::size_t>(h.nonZeros()), false);
    for (std::size_t k = 0; k < triplets.size(); ++k) {
      slots[k] = slot(triplets[k].row(), triplets[k].col());
      first[k] = !seen[static_cast<std::size_t>(slots[k])];
      seen[static_cast<std::size_t>(slots[k])] = true;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      diagonal[static_cast<std::size_t>(i)] = slot(i, i);
      full_diagonal = full_diagonal && diagonal[static_cast<std::size_t>(i)] >= 0;
    }
    damped = h;
  }

  Eigen::Index slot(Eigen::Index row, Eigen::Index column) const {
    const int* begin = h.innerIndexPtr() + h.outerIndexPtr()[column];
    const int* end = h.innerIndexPtr() + h.outerIndexPtr()[column + 1];
    const int* found = std::lower_bound(begin, end, static_cast<int>(row));
    if (found == end || *found != row) return -1;
    return static_cast<Eigen::Index>(found - h.innerIndexPtr());
  }

  void fill(const std::vector<Eigen::Triplet<double>>& triplets) {
    double* values = h.valuePtr();
    for (std::size_t k = 0; k < triplets.size(); ++k) {
      double& value = values[slots[k]];
      value = first[k] ? triplets[k].value() : value + triplets[k].value();
    }
  }

  // H + λ I, as copying H and adding λ to its diagonal entries gives it.
  const Eigen::SparseMatrix<double>& damp(double damping) {
    if (!full_diagonal) {
      damped = h;
      for (Eigen::Index i = 0; i < h.rows(); ++i) damped.coeffRef(i, i) += damping;
      return damped;
    }
    std::copy(h.valuePtr(), h.valuePtr() + h.nonZeros(), damped.valuePtr());
    for (const Eigen::Index i : diagonal) damped.valuePtr()[i] += damping;
    return damped;
  }
};

PoseGraph::PoseGraph() = default;
PoseGraph::~PoseGraph() = default;
PoseGraph::PoseGraph(PoseGraph&&) noexcept = default;
PoseGraph& PoseGraph::operator=(PoseGraph&&) noexcept = default;
PoseGraph::PoseGraph(const PoseGraph& other)
    : poses_(other.poses_), fixed_(other.fixed_), constraints_(other.constraints_) {}
PoseGraph& PoseGraph::operator=(const PoseGraph& other) {
  if (this != &other) *this = PoseGraph(other);
  return *this;
}

std::size_t PoseGraph::add_node(const Pose2& initial) {
  assembly_.reset();
  poses_.push_back(initial);
  fixed_.push_back(false);
  return poses_.size() - 1;
}

void PoseGraph::set_fixed(std::size_t node, bool fixed) {
  assembly_.reset();
  fixed_[node] = fixed;
}

std::size_t PoseGraph::add_relative(std::size_t from, std::size_t to, const Pose2& measurement,
                                    const Eigen::Matrix3d& information,
                                    const RobustKernel& kernel) {
  assembly_.reset();
  constraints_.push_back({from, to, false, measurement, information, kernel});
  return constraints_.size() - 1;
}

std::size_t PoseGraph::add_absolute(std::size_t node, const Pose2& measurement,
                                    const Eigen::Matrix3d& information,
                                    const RobustKernel& kernel) {
  assembly_.reset();
  constraints_.push_back({node, node, true, measurement, information, kernel});
  return constraints_.size() - 1;
}

Eigen::Vector3d PoseGraph::error(const Constraint& c) const {
  return c.absolute ? absolute_error(poses_[c.from], c.measurement)
                    : relative_terms(poses_[c.from], poses_[c.to], c.measurement).error;
}

double PoseGraph::constraint_squared_error(std::size_t index) const {
  const Constraint& c = constraints_[index];
  const Eigen::Vector3d e = error(c);
  return e.dot(c.information * e);
}

double PoseGraph::constraint_weight(std::size_t index) const {
  return constraints_[index].kernel.weight(constraint_squared_error(index));
}

double PoseGraph::chi_squared() const {
  double chi2 = 0.0;
  for (std::size_t i = 0; i < constraints_.size(); ++i) chi2 += constraint_squared_error(i);
  return chi2;
}

double PoseGraph::cost() const {
  double total = 0.0;
  for (std::size_t i = 0; i < constraints_.size(); ++i) {
    total += constraints_[i].kernel.cost(constraint_squared_error(i));
  }
  return total;
}

// The normal equations H Δ = −b of the reweighted problem at the current poses.
struct PoseGraph::Linearization {
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd gradient;  // b
  double cost = 0.0;
};

PoseGraph::Assembly& PoseGraph::assembly(const Linearization& lin) {
  const auto n = static_cast<Eigen::Index>(3 * poses_.size());
  if (!assembly_) assembly_ = std::make_unique<Assembly>(n, lin.triplets);
  assembly_->fill(lin.triplets);
  return *assembly_;
}

PoseGraph::Linearization PoseGraph::linearize() const {
  Linearization lin;
  lin.triplets.reserve(36 * constraints_.size() + 3 * poses_.size());
  lin.gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * poses_.size()));
  const auto add_block = [&](std::size_t row, std::size_t column, const Eigen::Matrix3d& block) {
    if (fixed_[row] || fixed_[column]) return;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        lin.triplets.emplace_back(static_cast<Eigen::Index>(3 * row) + r,
                                  static_cast<Eigen::Index>(3 * column) + c, block(r, c));
      }
    }
  };
  const auto add_gradient = [&](std::size_t node, const Eigen::Vector3d& g) {
    if (!fixed_[node]) lin.gradient.segment<3>(static_cast<Eigen::Index>(3 * node)) += g;
  };
  for (const Constraint& c : constraints_) {
    Eigen::Matrix3d a;
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    Eigen::Vector3d e;
    if (c.absolute) {
      e = absolute_error(poses_[c.from], c.measurement);
      a = Eigen::Matrix3d::Identity();
      a.topLeftCorner<2, 2>() = rotation(c.measurement.theta()).transpose();
    } else {
      const RelativeTerms t = relative_terms(poses_[c.from], poses_[c.to], c.measurement);
      e = t.error;
      a = t.a;
      b = t.b;
    }
    const double s = e.dot(c.information * e);
    lin.cost += c.kernel.cost(s);
    const Eigen::Matrix3d omega = c.kernel.weight(s) * c.information;
    add_block(c.from, c.from, a.transpose() * omega * a);
    add_gradient(c.from, a.transpose() * omega * e);
    if (c.absolute) continue;
    add_block(c.from, c.to, a.transpose() * omega * b);
    add_block(c.to, c.from, b.transpose() * omega * a);
    add_block(c.to, c.to, b.transpose() * omega * b);
    add_gradient(c.to, b.transpose() * omega * e);
  }
  // Fixed nodes keep an identity block (and a zero gradient), so that their step is zero.
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    if (!fixed_[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const auto index = static_cast<Eigen::Index>(3 * i) + k;
      lin.triplets.emplace_back(index, index, 1.0);
    }
  }
  return lin;
}

PoseGraphSolveSummary PoseGraph::solve(const PoseGraphSolveOptions& options) {
  PoseGraphSolveSummary summary;
  const auto n = static_cast<Eigen::Index>(3 * poses_.size());
  summary.cost_before = summary.cost_after = cost();
  if (n == 0) return summary;
  double damping = -1.0;  // relative λ; set from the first system's diagonal
  for (; summary.iterations < options.max_iterations; ++summary.iterations) {
    const Linearization lin = linearize();
    Assembly& system = assembly(lin);
    const Eigen::VectorXd diagonal = system.h.diagonal();
    if (damping < 0.0) damping = options.initial_damping * diagonal.maxCoeff();
    bool improved = false;
    // Levenberg-Marquardt: raise λ until the step lowers the robust cost (at most 10 times).
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      const Eigen::SparseMatrix<double>& damped = system.damp(damping);
      // The ordering depends on the pattern only, which stays while the graph's structure does.
      if (!system.analysed) {
        system.solver.analyzePattern(damped);
        system.analysed = true;
      }
      system.solver.factorize(damped);
      if (system.solver.info() != Eigen::Success) {
        throw std::runtime_error("pose graph: singular system");
      }
      const Eigen::VectorXd step = system.solver.solve(-lin.gradient);
      const std::vector<Pose2> before = poses_;
      double largest = 0.0;
      for (std::size_t i = 0; i < poses_.size(); ++i) {
        const Eigen::Vector3d d = step.segment<3>(static_cast<Eigen::Index>(3 * i));
        poses_[i] = moved(poses_[i], d);
        largest = std::max(largest, d.cwiseAbs().maxCoeff());
      }
      const double new_cost = cost();
      if (new_cost <= lin.cost || largest < options.step_tolerance) {
        improved = true;
        damping = std::max(damping / 3.0, 1e-12);
        summary.cost_after = new_cost;
        if (largest < options.step_tolerance) {
          ++summary.iterations;
          return summary;
        }
      } else {
        poses_ = before;
        damping *= 10.0;
      }
    }
    if (!improved) break;
  }
  summary.cost_after = cost();
  return summary;
}

int PoseGraph::optimize(int iterations) {
  int done = 0;
  for (; done < iterations; ++done) {
    const Linearization lin = linearize();
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(assembly(lin).h);
    if (solver.info() != Eigen::Success) throw std::runtime_error("pose graph: singular system");
    const Eigen::VectorXd step = solver.solve(-lin.gradient);
    double largest = 0.0;
    for (std::size_t i = 0; i < poses_.size(); ++i) {
      const Eigen::Vector3d d = step.segment<3>(static_cast<Eigen::Index>(3 * i));
      poses_[i] = moved(poses_[i], d);
      largest = std::max(largest, d.cwiseAbs().maxCoeff());
    }
    if (largest < 1e-6) {
      ++done;
      break;
    }
  }
  return done;
}

}  // namespace laserslam

#include "laserslam/slam/pose_graph.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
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

}  // namespace

std::size_t PoseGraph::add_node(const Pose2& initial) {
  poses_.push_back(initial);
  return poses_.size() - 1;
}

void PoseGraph::add_relative(std::size_t from, std::size_t to, const Pose2& measurement,
                             const Eigen::Matrix3d& information) {
  relatives_.push_back({from, to, measurement, information});
}

void PoseGraph::add_absolute(std::size_t node, const Pose2& measurement,
                             const Eigen::Matrix3d& information) {
  absolutes_.push_back({node, measurement, information});
}

double PoseGraph::chi_squared() const {
  double chi2 = 0.0;
  for (const Relative& r : relatives_) {
    const Eigen::Vector3d e = relative_terms(poses_[r.from], poses_[r.to], r.measurement).error;
    chi2 += e.dot(r.information * e);
  }
  for (const Absolute& a : absolutes_) {
    const Eigen::Vector3d e = absolute_error(poses_[a.node], a.measurement);
    chi2 += e.dot(a.information * e);
  }
  return chi2;
}

int PoseGraph::optimize(int iterations) {
  const auto n = static_cast<Eigen::Index>(3 * poses_.size());
  int done = 0;
  for (; done < iterations; ++done) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(36 * relatives_.size() + 9 * absolutes_.size());
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    const auto add_block = [&](std::size_t row, std::size_t column, const Eigen::Matrix3d& block) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          triplets.emplace_back(static_cast<Eigen::Index>(3 * row) + r,
                                static_cast<Eigen::Index>(3 * column) + c, block(r, c));
        }
      }
    };
    for (const Relative& r : relatives_) {
      const RelativeTerms t = relative_terms(poses_[r.from], poses_[r.to], r.measurement);
      const Eigen::Matrix3d ao = t.a.transpose() * r.information;
      const Eigen::Matrix3d bo = t.b.transpose() * r.information;
      add_block(r.from, r.from, ao * t.a);
      add_block(r.from, r.to, ao * t.b);
      add_block(r.to, r.from, bo * t.a);
      add_block(r.to, r.to, bo * t.b);
      b.segment<3>(static_cast<Eigen::Index>(3 * r.from)) += ao * t.error;
      b.segment<3>(static_cast<Eigen::Index>(3 * r.to)) += bo * t.error;
    }
    for (const Absolute& a : absolutes_) {
      const Eigen::Vector3d e = absolute_error(poses_[a.node], a.measurement);
      Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
      j.topLeftCorner<2, 2>() = rotation(a.measurement.theta()).transpose();
      add_block(a.node, a.node, j.transpose() * a.information * j);
      b.segment<3>(static_cast<Eigen::Index>(3 * a.node)) += j.transpose() * a.information * e;
    }
    Eigen::SparseMatrix<double> h(n, n);
    h.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(h);
    if (solver.info() != Eigen::Success) throw std::runtime_error("pose graph: singular system");
    const Eigen::VectorXd step = solver.solve(-b);
    double largest = 0.0;
    for (std::size_t i = 0; i < poses_.size(); ++i) {
      const Eigen::Vector3d d = step.segment<3>(static_cast<Eigen::Index>(3 * i));
      poses_[i] = Pose2(poses_[i].x() + d.x(), poses_[i].y() + d.y(), poses_[i].theta() + d.z());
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

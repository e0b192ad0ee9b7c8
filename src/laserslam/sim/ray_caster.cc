#include "laserslam/sim/ray_caster.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

constexpr double kMinRange = 1e-9;  // a face at the ray's origin is not a hit
constexpr double kInf = std::numeric_limits<double>::infinity();

// Whether segment a-b touches the axis-aligned box [lo, hi] (Liang-Barsky clipping).
bool segment_touches_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

template <typename T>
void flatten(const std::vector<std::vector<T>>& lists, std::vector<std::uint32_t>& offsets,
             std::vector<T>& items) {
  offsets.assign(lists.size() + 1, 0);
  std::size_t total = 0;
  for (std::size_t c = 0; c < lists.size(); ++c) {
    offsets[c] = static_cast<std::uint32_t>(total);
    total += lists[c].size();
  }
  offsets[lists.size()] = static_cast<std::uint32_t>(total);
  items.clear();
  items.reserve(total);
  for (const auto& list : lists) items.insert(items.end(), list.begin(), list.end());
}

}  // namespace

void RayCasterOptions::validate() const {
  require_positive(cell_size_m, "cell_size_m");
  require_positive(max_cells, "max_cells");
}

RayCaster::RayCaster(World world, const RayCasterOptions& options) : world_(std::move(world)) {
  options.validate();
  validate_world(world_);
  cell_size_m_ = options.cell_size_m;
  const auto bounds = world_.bounds();
  if (bounds) {
    const Eigen::Vector2d size = bounds->size() + Eigen::Vector2d::Constant(2.0 * cell_size_m_);
    const double cells = std::ceil(size.x() / cell_size_m_) * std::ceil(size.y() / cell_size_m_);
    if (cells > static_cast<double>(options.max_cells)) {
      cell_size_m_ = 1.01 * std::sqrt(size.x() * size.y() / static_cast<double>(options.max_cells));
    }
    grid_min_ = bounds->min - Eigen::Vector2d::Constant(cell_size_m_);
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_size_m_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_size_m_)));
  }
  build_index();
}

void RayCaster::build_index() {
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::vector<Edge>> edges(cells);
  std::vector<std::vector<Circle>> circles(cells);
  std::vector<std::vector<std::uint32_t>> caps(cells);
  const double ceiling = world_.ceiling_height_m.value_or(kInf);
  const auto cell_range = [this](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    const auto index = [this](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / cell_size_m_)), 0, n - 1);
    };
    return std::array<int, 4>{index(lo.x(), grid_min_.x(), nx_), index(lo.y(), grid_min_.y(), ny_),
                              index(hi.x(), grid_min_.x(), nx_), index(hi.y(), grid_min_.y(), ny_)};
  };
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(1e-9);
  caps_.clear();
  for (std::size_t i = 0; i < world_.prisms.size(); ++i) {
    const Prism& prism = world_.prisms[i];
    Caps cap{prism.footprint[0],
             prism.footprint[0],
             prism.base_m,
             prism.top_m,
             world_.has_floor ? prism.base_m > 1e-9 : true,
             prism.top_m < ceiling - 1e-9};
    const std::size_t n = prism.footprint.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& a = prism.footprint[k];
      const Eigen::Vector2d& b = prism.footprint[(k + 1) % n];
      cap.min = cap.min.cwiseMin(a);
      cap.max = cap.max.cwiseMax(a);
      const Edge edge{a.x(),
                      a.y(),
                      b.x() - a.x(),
                      b.y() - a.y(),
                      prism.base_m,
                      prism.top_m,
                      static_cast<std::int32_t>(i)};
      const auto r = cell_range(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin);
      for (int y = r[1]; y <= r[3]; ++y) {
        for (int x = r[0]; x <= r[2]; ++x) {
          const Eigen::Vector2d lo = grid_min_ + cell_size_m_ * Eigen::Vector2d(x, y);
          if (segment_touches_box(a, b, lo - margin,
                                  lo + Eigen::Vector2d::Constant(cell_size_m_) + margin)) {
            edges[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(x)]
                .push_back(edge);
          }
        }
      }
    }
    caps_.push_back(cap);
    if (cap.base_cap || cap.top_cap) {
      const auto r = cell_range(cap.min - margin, cap.max + margin);
      for (int y = r[1]; y <= r[3]; ++y) {
        for (int x = r[0]; x <= r[2]; ++x) {
          caps[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
               static_cast<std::size_t>(x)]
              .push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  }
  for (std::size_t i = 0; i < world_.cylinders.size(); ++i) {
    const Cylinder& c = world_.cylinders[i];
    const Circle circle{c.center.x(),
                        c.center.y(),
                        c.radius_m,
                        c.base_m,
                        c.top_m,
                        static_cast<std::int32_t>(world_.prisms.size() + i),
                        world_.has_floor ? c.base_m > 1e-9 : true,
                        c.top_m < ceiling - 1e-9};
    const Eigen::Vector2d r_vec = Eigen::Vector2d::Constant(c.radius_m) + margin;
    const auto r = cell_range(c.center - r_vec, c.center + r_vec);
    for (int y = r[1]; y <= r[3]; ++y) {
      for (int x = r[0]; x <= r[2]; ++x) {
        circles[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
                static_cast<std::size_t>(x)]
            .push_back(circle);
      }
    }
  }
  flatten(edges, edge_offsets_, cell_edges_);
  flatten(circles, circle_offsets_, cell_circles_);
  flatten(caps, cap_offsets_, cell_caps_);
}

void RayCaster::test_cell(std::size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          double t0, double t1, Best& best) const {
  const double ox = o.x();
  const double oy = o.y();
  const double oz = o.z();
  const double dx = d.x();
  const double dy = d.y();
  const double dz = d.z();
  // Vertical faces along footprint edges: o + t·d = a + s·e with s in [0, 1].
  for (std::uint32_t k = edge_offsets_[cell], end = edge_offsets_[cell + 1]; k < end; ++k) {
    const Edge& e = cell_edges_[k];
    const double denom = dx * e.ey - dy * e.ex;
    if (denom == 0.0) continue;
    const double wx = e.ax - ox;
    const double wy = e.ay - oy;
    const double t = (wx * e.ey - wy * e.ex) / denom;
    if (!(t > kMinRange && t < best.t)) continue;
    const double s = (wx * dy - wy * dx) / denom;
    if (s < 0.0 || s > 1.0) continue;
    const double z = oz + t * dz;
    if (z < e.base || z > e.top) continue;
    Eigen::Vector3d normal(e.ey, -e.ex, 0.0);
    normal.normalize();
    if (normal.x() * dx + normal.y() * dy > 0.0) normal = -normal;
    best = {t, Surface::kSide, e.object, normal};
  }
  // Cylinders: |(o + t·d - c)_xy| = r, plus their discs.
  for (std::uint32_t k = circle_offsets_[cell], end = circle_offsets_[cell + 1]; k < end; ++k) {
    const Circle& c = cell_circles_[k];
    const double wx = ox - c.cx;
    const double wy = oy - c.cy;
    const double a = dx * dx + dy * dy;
    const double b = wx * dx + wy * dy;
    const double q = wx * wx + wy * wy - c.radius * c.radius;
    if (a > 0.0) {
      const double discriminant = b * b - a * q;
      if (discriminant >= 0.0) {
        const double root = std::sqrt(discriminant);
        double t = (-b - root) / a;
        if (t <= kMinRange) t = (-b + root) / a;  // origin inside: the far wall
        const double z = oz + t * dz;
        if (t > kMinRange && t < best.t && z >= c.base && z <= c.top) {
          Eigen::Vector3d normal(wx + t * dx, wy + t * dy, 0.0);
          normal.normalize();
          if (normal.x() * dx + normal.y() * dy > 0.0) normal = -normal;
          best = {t, Surface::kSide, c.object, normal};
        }
      }
    }
    if (dz != 0.0) {
      for (int top = 0; top < 2; ++top) {
        if (!(top != 0 ? c.top_cap : c.base_cap)) continue;
        const double t = ((top != 0 ? c.top : c.base) - oz) / dz;
        if (!(t > kMinRange && t < best.t)) continue;
        const double px = wx + t * dx;
        const double py = wy + t * dy;
        if (px * px + py * py > c.radius * c.radius) continue;
        best = {t, top != 0 ? Surface::kTop : Surface::kBottom, c.object,
                Eigen::Vector3d(0.0, 0.0, dz > 0.0 ? -1.0 : 1.0)};
      }
    }
  }
  // Horizontal caps of prisms whose top or base is not the floor or ceiling. A cap point lies in
  // exactly one cell, so it is tested only in the cell the ray is crossing at that moment.
  if (dz == 0.0) return;
  for (std::uint32_t k = cap_offsets_[cell], end = cap_offsets_[cell + 1]; k < end; ++k) {
    const std::uint32_t index = cell_caps_[k];
    const Caps& cap = caps_[index];
    for (int top = 0; top < 2; ++top) {
      if (!(top != 0 ? cap.top_cap : cap.base_cap)) continue;
      const double t = ((top != 0 ? cap.top : cap.base) - oz) / dz;
      if (!(t > kMinRange && t < best.t && t >= t0 - 1e-9 && t <= t1 + 1e-9)) continue;
      const Eigen::Vector2d p(ox + t * dx, oy + t * dy);
      if (p.x() < cap.min.x() || p.y() < cap.min.y() || p.x() > cap.max.x() ||
          p.y() > cap.max.y()) {
        continue;
      }
      if (!point_in_polygon(world_.prisms[index].footprint, p)) continue;
      best = {t, top != 0 ? Surface::kTop : Surface::kBottom, static_cast<int>(index),
              Eigen::Vector3d(0.0, 0.0, dz > 0.0 ? -1.0 : 1.0)};
    }
  }
}

RayHit RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range_m) const {
  Best best{max_range_m, Surface::kNone, -1, Eigen::Vector3d::Zero()};
  const double dz = direction.z();
  if (world_.has_floor && dz < 0.0 && origin.z() > 0.0) {
    const double t = -origin.z() / dz;
    if (t < best.t) best = {t, Surface::kFloor, -1, Eigen::Vector3d::UnitZ()};
  }
  if (world_.ceiling_height_m && dz > 0.0 && origin.z() < *world_.ceiling_height_m) {
    const double t = (*world_.ceiling_height_m - origin.z()) / dz;
    if (t < best.t) best = {t, Surface::kCeiling, -1, -Eigen::Vector3d::UnitZ()};
  }
  if (nx_ > 0) {
    // Clip the horizontal projection of the ray to the grid.
    const Eigen::Vector2d lo = grid_min_;
    const Eigen::Vector2d hi = grid_min_ + cell_size_m_ * Eigen::Vector2d(nx_, ny_);
    double t_in = 0.0;
    double t_out = best.t;
    bool inside = true;
    for (int axis = 0; axis < 2 && inside; ++axis) {
      const double o = origin[axis];
      const double d = direction[axis];
      if (std::abs(d) < 1e-15) {
        inside = o >= lo[axis] && o <= hi[axis];
        continue;
      }
      double ta = (lo[axis] - o) / d;
      double tb = (hi[axis] - o) / d;
      if (ta > tb) std::swap(ta, tb);
      t_in = std::max(t_in, ta);
      t_out = std::min(t_out, tb);
    }
    if (inside && t_in <= t_out) {
      const double dx = direction.x();
      const double dy = direction.y();
      const double px = origin.x() + t_in * dx;
      const double py = origin.y() + t_in * dy;
      int ix = std::clamp(static_cast<int>(std::floor((px - lo.x()) / cell_size_m_)), 0, nx_ - 1);
      int iy = std::clamp(static_cast<int>(std::floor((py - lo.y()) / cell_size_m_)), 0, ny_ - 1);
      const int step_x = dx > 0.0 ? 1 : -1;
      const int step_y = dy > 0.0 ? 1 : -1;
      const bool moves_x = std::abs(dx) >= 1e-15;
      const bool moves_y = std::abs(dy) >= 1e-15;
      double next_x =
          moves_x ? (lo.x() + (ix + (dx > 0.0 ? 1 : 0)) * cell_size_m_ - origin.x()) / dx : kInf;
      double next_y =
          moves_y ? (lo.y() + (iy + (dy > 0.0 ? 1 : 0)) * cell_size_m_ - origin.y()) / dy : kInf;
      const double delta_x = moves_x ? cell_size_m_ / std::abs(dx) : kInf;
      const double delta_y = moves_y ? cell_size_m_ / std::abs(dy) : kInf;
      double t0 = t_in;
      while (true) {
        const double t1 = std::min(next_x, next_y);
        const std::size_t cell = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
                                 static_cast<std::size_t>(ix);
        test_cell(cell, origin, direction, t0, t1, best);
        if (best.t <= t1) break;
        if (next_x < next_y) {
          ix += step_x;
          if (ix < 0 || ix >= nx_) break;
          t0 = next_x;
          next_x += delta_x;
        } else {
          iy += step_y;
          if (iy < 0 || iy >= ny_) break;
          t0 = next_y;
          next_y += delta_y;
        }
        if (t0 > best.t) break;
      }
    }
  }
  RayHit hit;
  if (best.surface != Surface::kNone) {
    hit.range_m = best.t;
    hit.normal = best.normal;
    hit.surface = best.surface;
    hit.object = best.object;
  }
  return hit;
}

}  // namespace laserslam

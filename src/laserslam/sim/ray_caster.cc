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

// Per-cell lists as compressed rows: the items of cell c are [offsets[c], offsets[c + 1]).
template <typename T>
struct CompressedRows {
  std::vector<std::uint32_t> offsets;
  std::vector<T> items;
};

template <typename T>
CompressedRows<T> flatten(const std::vector<std::vector<T>>& lists) {
  CompressedRows<T> rows;
  rows.offsets.assign(lists.size() + 1, 0);
  std::size_t total = 0;
  for (std::size_t c = 0; c < lists.size(); ++c) {
    rows.offsets[c] = static_cast<std::uint32_t>(total);
    total += lists[c].size();
  }
  rows.offsets[lists.size()] = static_cast<std::uint32_t>(total);
  rows.items.reserve(total);
  for (const auto& list : lists) rows.items.insert(rows.items.end(), list.begin(), list.end());
  return rows;
}

const Eigen::Vector2d kCellMargin = Eigen::Vector2d::Constant(1e-9);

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

// The per-cell lists while the index is built: each face is copied into every cell it touches.
class RayCaster::IndexBuilder {
 public:
  explicit IndexBuilder(const RayCaster& caster)
      : caster_(caster),
        cells_(static_cast<std::size_t>(caster.nx_) * static_cast<std::size_t>(caster.ny_)),
        edges(cells_),
        circles(cells_),
        caps(cells_) {}

  // Cells [x0, y0, x1, y1] (inclusive) that the box [lo, hi] covers, clamped to the grid.
  std::array<int, 4> cell_range(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
    const auto index = [this](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / caster_.cell_size_m_)), 0,
                        n - 1);
    };
    const Eigen::Vector2d& g = caster_.grid_min_;
    return std::array<int, 4>{index(lo.x(), g.x(), caster_.nx_), index(lo.y(), g.y(), caster_.ny_),
                              index(hi.x(), g.x(), caster_.nx_), index(hi.y(), g.y(), caster_.ny_)};
  }
  std::size_t cell(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(caster_.nx_) +
           static_cast<std::size_t>(x);
  }

  // The footprint edge a-b into every cell its segment touches.
  void add_edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Edge& edge) {
    const double size = caster_.cell_size_m_;
    const auto r = cell_range(a.cwiseMin(b) - kCellMargin, a.cwiseMax(b) + kCellMargin);
    for (int y = r[1]; y <= r[3]; ++y) {
      for (int x = r[0]; x <= r[2]; ++x) {
        const Eigen::Vector2d lo = caster_.grid_min_ + size * Eigen::Vector2d(x, y);
        if (segment_touches_box(a, b, lo - kCellMargin,
                                lo + Eigen::Vector2d::Constant(size) + kCellMargin)) {
          edges[cell(x, y)].push_back(edge);
        }
      }
    }
  }

  // Prism i's faces; returns its caps (bounding box of the footprint, which caps it has).
  Caps add_prism(std::size_t i, double ceiling) {
    const Prism& prism = caster_.world_.prisms[i];
    Caps cap{prism.footprint[0],
             prism.footprint[0],
             prism.base_m,
             prism.top_m,
             caster_.world_.has_floor ? prism.base_m > 1e-9 : true,
             prism.top_m < ceiling - 1e-9};
    const std::size_t n = prism.footprint.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& a = prism.footprint[k];
      const Eigen::Vector2d& b = prism.footprint[(k + 1) % n];
      cap.min = cap.min.cwiseMin(a);
      cap.max = cap.max.cwiseMax(a);
      add_edge(a, b,
               Edge{a.x(), a.y(), b.x() - a.x(), b.y() - a.y(), prism.base_m, prism.top_m,
                    static_cast<std::int32_t>(i)});
    }
    if (cap.base_cap || cap.top_cap) {
      const auto r = cell_range(cap.min - kCellMargin, cap.max + kCellMargin);
      for (int y = r[1]; y <= r[3]; ++y) {
        for (int x = r[0]; x <= r[2]; ++x)
          caps[cell(x, y)].push_back(static_cast<std::uint32_t>(i));
      }
    }
    return cap;
  }

  void add_cylinder(std::size_t i, double ceiling) {
    const World& world = caster_.world_;
    const Cylinder& c = world.cylinders[i];
    const Circle circle{c.center.x(),
                        c.center.y(),
                        c.radius_m,
                        c.base_m,
                        c.top_m,
                        static_cast<std::int32_t>(world.prisms.size() + i),
                        world.has_floor ? c.base_m > 1e-9 : true,
                        c.top_m < ceiling - 1e-9};
    const Eigen::Vector2d r_vec = Eigen::Vector2d::Constant(c.radius_m) + kCellMargin;
    const auto r = cell_range(c.center - r_vec, c.center + r_vec);
    for (int y = r[1]; y <= r[3]; ++y) {
      for (int x = r[0]; x <= r[2]; ++x) circles[cell(x, y)].push_back(circle);
    }
  }

 private:
  const RayCaster& caster_;
  std::size_t cells_;

 public:
  std::vector<std::vector<Edge>> edges;
  std::vector<std::vector<Circle>> circles;
  std::vector<std::vector<std::uint32_t>> caps;
};

void RayCaster::build_index() {
  IndexBuilder builder(*this);
  const double ceiling = world_.ceiling_height_m.value_or(kInf);
  caps_.clear();
  for (std::size_t i = 0; i < world_.prisms.size(); ++i) {
    caps_.push_back(builder.add_prism(i, ceiling));
  }
  for (std::size_t i = 0; i < world_.cylinders.size(); ++i) builder.add_cylinder(i, ceiling);
  auto edges = flatten(builder.edges);
  edge_offsets_ = std::move(edges.offsets);
  cell_edges_ = std::move(edges.items);
  auto circles = flatten(builder.circles);
  circle_offsets_ = std::move(circles.offsets);
  cell_circles_ = std::move(circles.items);
  auto caps = flatten(builder.caps);
  cap_offsets_ = std::move(caps.offsets);
  cell_caps_ = std::move(caps.items);
}

// Vertical faces along footprint edges: o + t·d = a + s·e with s in [0, 1].
RayCaster::Best RayCaster::hit_edges(std::size_t cell, const Eigen::Vector3d& o,
                                     const Eigen::Vector3d& d, Best best) const {
  const double dx = d.x();
  const double dy = d.y();
  for (std::uint32_t k = edge_offsets_[cell], end = edge_offsets_[cell + 1]; k < end; ++k) {
    const Edge& e = cell_edges_[k];
    const double denom = dx * e.ey - dy * e.ex;
    if (denom == 0.0) continue;
    const double wx = e.ax - o.x();
    const double wy = e.ay - o.y();
    const double t = (wx * e.ey - wy * e.ex) / denom;
    if (!(t > kMinRange && t < best.t)) continue;
    const double s = (wx * dy - wy * dx) / denom;
    if (s < 0.0 || s > 1.0) continue;
    const double z = o.z() + t * d.z();
    if (z < e.base || z > e.top) continue;
    Eigen::Vector3d normal(e.ey, -e.ex, 0.0);
    normal.normalize();
    if (normal.x() * dx + normal.y() * dy > 0.0) normal = -normal;
    best = {t, Surface::kSide, e.object, normal};
  }
  return best;
}

// Cylinders: |(o + t·d - c)_xy| = r, plus their discs.
RayCaster::Best RayCaster::hit_circles(std::size_t cell, const Eigen::Vector3d& o,
                                       const Eigen::Vector3d& d, Best best) const {
  const double dx = d.x();
  const double dy = d.y();
  const double dz = d.z();
  for (std::uint32_t k = circle_offsets_[cell], end = circle_offsets_[cell + 1]; k < end; ++k) {
    const Circle& c = cell_circles_[k];
    const double wx = o.x() - c.cx;
    const double wy = o.y() - c.cy;
    const double a = dx * dx + dy * dy;
    const double b = wx * dx + wy * dy;
    const double q = wx * wx + wy * wy - c.radius * c.radius;
    const double discriminant = b * b - a * q;
    if (a > 0.0 && discriminant >= 0.0) {
      const double root = std::sqrt(discriminant);
      double t = (-b - root) / a;
      if (t <= kMinRange) t = (-b + root) / a;  // origin inside: the far wall
      const double z = o.z() + t * dz;
      if (t > kMinRange && t < best.t && z >= c.base && z <= c.top) {
        Eigen::Vector3d normal(wx + t * dx, wy + t * dy, 0.0);
        normal.normalize();
        if (normal.x() * dx + normal.y() * dy > 0.0) normal = -normal;
        best = {t, Surface::kSide, c.object, normal};
      }
    }
    for (int top = 0; top < 2 && dz != 0.0; ++top) {
      if (!(top != 0 ? c.top_cap : c.base_cap)) continue;
      const double t = ((top != 0 ? c.top : c.base) - o.z()) / dz;
      if (!(t > kMinRange && t < best.t)) continue;
      const double px = wx + t * dx;
      const double py = wy + t * dy;
      if (px * px + py * py > c.radius * c.radius) continue;
      best = {t, top != 0 ? Surface::kTop : Surface::kBottom, c.object,
              Eigen::Vector3d(0.0, 0.0, dz > 0.0 ? -1.0 : 1.0)};
    }
  }
  return best;
}

// Horizontal caps of prisms whose top or base is not the floor or ceiling. A cap point lies in
// exactly one cell, so it is tested only in the cell the ray is crossing at that moment, t0..t1.
RayCaster::Best RayCaster::hit_caps(std::size_t cell, const Eigen::Vector3d& o,
                                    const Eigen::Vector3d& d, double t0, double t1,
                                    Best best) const {
  const double dz = d.z();
  if (dz == 0.0) return best;
  for (std::uint32_t k = cap_offsets_[cell], end = cap_offsets_[cell + 1]; k < end; ++k) {
    const std::uint32_t index = cell_caps_[k];
    const Caps& cap = caps_[index];
    for (int top = 0; top < 2; ++top) {
      if (!(top != 0 ? cap.top_cap : cap.base_cap)) continue;
      const double t = ((top != 0 ? cap.top : cap.base) - o.z()) / dz;
      if (!(t > kMinRange && t < best.t && t >= t0 - 1e-9 && t <= t1 + 1e-9)) continue;
      const Eigen::Vector2d p(o.x() + t * d.x(), o.y() + t * d.y());
      if (p.x() < cap.min.x() || p.y() < cap.min.y() || p.x() > cap.max.x() ||
          p.y() > cap.max.y()) {
        continue;
      }
      if (!point_in_polygon(world_.prisms[index].footprint, p)) continue;
      best = {t, top != 0 ? Surface::kTop : Surface::kBottom, static_cast<int>(index),
              Eigen::Vector3d(0.0, 0.0, dz > 0.0 ? -1.0 : 1.0)};
    }
  }
  return best;
}

RayCaster::Best RayCaster::test_cell(std::size_t cell, const Eigen::Vector3d& o,
                                     const Eigen::Vector3d& d, double t0, double t1,
                                     Best best) const {
  best = hit_edges(cell, o, d, best);
  best = hit_circles(cell, o, d, best);
  return hit_caps(cell, o, d, t0, t1, best);
}

RayCaster::Best RayCaster::hit_floor_or_ceiling(const Eigen::Vector3d& origin,
                                                const Eigen::Vector3d& direction,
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
  return best;
}

std::optional<std::pair<double, double>> RayCaster::clip_to_grid(const Eigen::Vector3d& origin,
                                                                 const Eigen::Vector3d& direction,
                                                                 double t_max) const {
  const Eigen::Vector2d lo = grid_min_;
  const Eigen::Vector2d hi = grid_min_ + cell_size_m_ * Eigen::Vector2d(nx_, ny_);
  double t_in = 0.0;
  double t_out = t_max;
  for (int axis = 0; axis < 2; ++axis) {
    const double o = origin[axis];
    const double d = direction[axis];
    if (std::abs(d) < 1e-15) {
      if (o < lo[axis] || o > hi[axis]) return std::nullopt;
      continue;
    }
    double ta = (lo[axis] - o) / d;
    double tb = (hi[axis] - o) / d;
    if (ta > tb) std::swap(ta, tb);
    t_in = std::max(t_in, ta);
    t_out = std::min(t_out, tb);
  }
  if (t_in > t_out) return std::nullopt;
  return std::make_pair(t_in, t_out);
}

// Walks the cells along the ray's horizontal projection from t_in (Amanatides & Woo) until a
// cell ends beyond the nearest hit or the ray leaves the grid.
RayCaster::Best RayCaster::walk_cells(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double t_in,
                                      Best best) const {
  const Eigen::Vector2d& lo = grid_min_;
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
    const std::size_t cell =
        static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
    best = test_cell(cell, origin, direction, t0, t1, best);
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
  return best;
}

RayHit RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range_m) const {
  Best best = hit_floor_or_ceiling(origin, direction, max_range_m);
  if (nx_ > 0) {
    if (const auto clipped = clip_to_grid(origin, direction, best.t)) {
      best = walk_cells(origin, direction, clipped->first, best);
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

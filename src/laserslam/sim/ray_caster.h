#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "laserslam/sim/world.h"

namespace laserslam {

enum class Surface : std::uint8_t {
  kNone,     // nothing within the maximum range
  kFloor,    // the plane z = 0
  kCeiling,  // the plane z = ceiling_height_m
  kSide,     // a prism's or cylinder's vertical face
  kTop,      // the upper face of a prism or cylinder (table top, flower bed)
  kBottom,   // the lower face of an object whose base is above the floor
};

struct RayHit {
  double range_m = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, facing the ray's origin
  Surface surface = Surface::kNone;
  int object = -1;  // index into the world's objects (prisms, then cylinders); -1 floor/ceiling

  bool hit() const { return surface != Surface::kNone; }
};

struct RayCasterOptions {
  // Edge length of the uniform grid cells that index the footprints. Small cells test fewer
  // faces per cell but step through more cells; 1 m is fastest for the built-in worlds (see
  // bench/ray_cast_benchmark.cc); worlds of many tiny boxes (occupancy maps) may prefer less.
  double cell_size_m = 1.0;
  // The grid is coarsened when it would need more cells than this (huge worlds).
  std::int64_t max_cells = 4'000'000;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("cell_size_m", cell_size_m);
    v("max_cells", max_cells);
  }
  void validate() const;
};

// Exact 3D ray casting against a World: vertical faces and horizontal caps of prisms, cylinders,
// the floor and the ceiling; the nearest surface wins. Footprint edges and cylinders are stored
// per cell of a uniform 2D grid (copied into each cell they cross, so that a cell's faces are
// contiguous in memory) and a ray walks the grid cells along its horizontal projection
// (Amanatides & Woo 1987), stopping at the first cell that ends beyond the nearest hit, so the
// cost of a beam depends on the cells it crosses, not on the size of the world. Immutable after
// construction: cast() may be called from many threads.
class RayCaster {
 public:
  explicit RayCaster(World world, const RayCasterOptions& options = {});

  // `direction` must be a unit vector; hits beyond max_range_m are not reported.
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              double max_range_m) const;

  const World& world() const { return world_; }
  double cell_size_m() const { return cell_size_m_; }
  std::size_t indexed_faces() const { return cell_edges_.size() + cell_circles_.size(); }

 private:
  struct Edge {
    double ax, ay, ex, ey;  // start point and (end - start)
    double base, top;
    std::int32_t object;
  };
  struct Circle {
    double cx, cy, radius;
    double base, top;
    std::int32_t object;
    bool base_cap, top_cap;
  };
  struct Caps {  // horizontal faces of a prism that are not already the floor or ceiling
    Eigen::Vector2d min, max;
    double base, top;
    bool base_cap, top_cap;
  };
  struct Best {
    double t;
    Surface surface;
    int object;
    Eigen::Vector3d normal;
  };

  class IndexBuilder;

  void build_index();
  // Each returns `best`, or the nearer hit this cell's faces (or the floor, the ceiling) give.
  Best hit_edges(std::size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                 Best best) const;
  Best hit_circles(std::size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                   Best best) const;
  Best hit_caps(std::size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                double t1, Best best) const;
  Best test_cell(std::size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                 double t1, Best best) const;
  Best hit_floor_or_ceiling(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range_m) const;
  // Where the ray's horizontal projection enters and leaves the grid, before t_max.
  std::optional<std::pair<double, double>> clip_to_grid(const Eigen::Vector3d& origin,
                                                        const Eigen::Vector3d& direction,
                                                        double t_max) const;
  Best walk_cells(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_in,
                  Best best) const;

  World world_;
  double cell_size_m_ = 0.5;
  Eigen::Vector2d grid_min_ = Eigen::Vector2d::Zero();
  int nx_ = 0;
  int ny_ = 0;
  std::vector<Caps> caps_;  // one per prism
  // Compressed rows: faces of cell c are [offsets[c], offsets[c + 1]).
  std::vector<std::uint32_t> edge_offsets_;
  std::vector<Edge> cell_edges_;
  std::vector<std::uint32_t> circle_offsets_;
  std::vector<Circle> cell_circles_;
  std::vector<std::uint32_t> cap_offsets_;
  std::vector<std::uint32_t> cell_caps_;  // prism indices
};

}  // namespace laserslam

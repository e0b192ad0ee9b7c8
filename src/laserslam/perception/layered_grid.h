#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "laserslam/grid/cell.h"
#include "laserslam/perception/scan_projection.h"

namespace laserslam {

// What the lawn map says about a cell of the ground.
enum class LawnLayer : std::uint8_t { kUnknown, kFree, kLowObject, kObstacle };
const char* lawn_layer_name(LawnLayer layer);

struct LayeredGridOptions {
  double resolution_m = 0.05;
  // Scans that must end a beam in a cell at obstacle (low-object) height for it to be one.
  int min_obstacle_hits = 2;
  int min_low_object_hits = 1;
  // Share of the cell's observations that must say "obstacle": obstacle hits against rays that
  // crossed the cell or hit the ground in it.
  double obstacle_ratio = 0.5;
  // Share of the cell's surface hits that must be on a low object (against ground hits).
  double low_object_ratio = 0.5;
  // Only scans tilted at most this much (level scans) count rays as evidence against tall
  // obstacles: a tilted scan's beams run under overhangs such as a table top, and its nearly
  // level side beams only repeat the level scan's rays (which would count a grazed face twice).
  double level_tilt_rad = 0.01;
  // Repeated passes: a ray of a later pass that runs over a cell lower than the top of the low
  // object an earlier pass saw there, by at least this margin, shows that object gone (it would
  // have stopped the ray). Without this a pass would only replace the cells where its beams
  // end, and a tilted scan's beams reach the ground only on one arc per tilt.
  double refute_margin_m = 0.03;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("resolution_m", resolution_m);
    v("level_tilt_rad", level_tilt_rad);
    v("min_obstacle_hits", min_obstacle_hits);
    v("min_low_object_hits", min_low_object_hits);
    v("obstacle_ratio", obstacle_ratio);
    v("low_object_ratio", low_object_ratio);
    v("refute_margin_m", refute_margin_m);
  }
  void validate() const;
};

// Evidence held for one cell. Two parts, each stamped with the pass that produced it:
//  - tall obstacles: scans that ended an obstacle-height beam here, and level scans whose rays
//    crossed the cell instead;
//  - surface: scans that saw a low object here, and scans that saw the ground here.
// A level ray crossing a cell says nothing about low objects, so it refreshes only the first.
struct LayeredCell {
  std::uint16_t obstacle_hits = 0;
  std::uint16_t crossings = 0;
  std::uint16_t low_hits = 0;
  std::uint16_t ground_hits = 0;
  std::int32_t obstacle_pass = -1;  // -1: never observed
  std::int32_t surface_pass = -1;
  float last_seen_s = 0.0F;  // time of the latest observation of either part
  float low_top_m = 0.0F;    // highest low-object hit above the ground in surface_pass
  // Per-scan bookkeeping, so that one scan counts at most once per cell and kind.
  std::uint32_t scan_serial = 0;
  std::uint8_t scan_flags = 0;
};

// The layered lawn map: obstacle, low object, free/mowable, unknown. Repeated passes: evidence
// carries the index of the pass that produced it, and the first observation of a cell's part
// in a later pass discards that part's older evidence (per-cell "last pass wins"), so a flower
// bed that was moved shows at its new place only, wherever the new pass saw the old place: where
// its beams ended, or where its rays ran lower than the old object's top.
// Observations from an older pass than the cell's are ignored. Cells live in 32x32 tiles
// allocated on first touch, so the map grows with the field.
class LayeredGrid {
 public:
  struct StoredPoint {
    Eigen::Vector3f point_m;
    Cell cell;  // of the exact (double) point, which the float copy may miss at a border
    float height_m;
    float timestamp_s;
    float tilt_rad;  // of the scan (0: level)
    std::int32_t pass;
    HeightClass height_class;
  };

  explicit LayeredGrid(LayeredGridOptions options = {});

  void insert(const ProjectedGimbalScan& scan, int pass);

  double resolution_m() const { return options_.resolution_m; }
  Cell cell_of(const Eigen::Vector2d& point_m) const {
    return laserslam::cell_of(point_m, options_.resolution_m);
  }
  const LayeredCell* find(const Cell& cell) const;
  LawnLayer layer(const Cell& cell) const;
  std::optional<std::pair<Cell, Cell>> bounds() const;  // of the observed cells
  std::size_t scans_inserted() const { return serial_; }

  // Every hit inserted; is_current() tells whether its cell still holds its pass's evidence.
  const std::vector<StoredPoint>& points() const { return points_; }
  bool is_current(const StoredPoint& point) const;

 private:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;
  using Tile = std::array<LayeredCell, static_cast<std::size_t>(kTileSize) * kTileSize>;
  static std::uint64_t tile_key(int tile_x, int tile_y);
  LayeredCell& touch(const Cell& cell);
  // The scan's hits into their cells' counts (and points_), each counted once per scan.
  void insert_end_points(const ProjectedGimbalScan& scan, int pass);
  // The cells a level ray to `end` crosses above the scan's crossing height count a crossing
  // (not the end cell of a hit, nor a cell where this scan ended a beam).
  void insert_crossings(const ProjectedGimbalScan& scan, const Eigen::Vector3d& end,
                        bool ends_in_hit, int pass, float time);
  // Rays of `scan` that run lower over a cell than an earlier pass's low object there.
  void refute_older_low_objects(const ProjectedGimbalScan& scan, int pass);

  LayeredGridOptions options_;
  std::unordered_map<std::uint64_t, std::unique_ptr<Tile>> tiles_;
  std::optional<std::pair<Cell, Cell>> bounds_;
  std::vector<StoredPoint> points_;
  std::uint32_t serial_ = 0;
};

}  // namespace laserslam

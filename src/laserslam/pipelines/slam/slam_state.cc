#include "laserslam/pipelines/slam/slam_state.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"

namespace laserslam {
namespace {

static_assert(std::endian::native == std::endian::little, "state files are little-endian");

constexpr const char* kMagic = "LASERSLAM-STATE";
constexpr int kTileSize = OccupancyGrid::kTileSize;

template <typename T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::string pose_text(const Pose2& pose) {
  std::ostringstream text;
  text.precision(17);
  text << pose.x() << " " << pose.y() << " " << pose.theta();
  return text.str();
}

class StateReader {
 public:
  explicit StateReader(const std::filesystem::path& path)
      : path_(path.string()), in_(path, std::ios::binary) {
    if (!in_) throw InputError(path_, 0, "", "no such state file");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw InputError(path_, line_, field, message);
  }
  std::string line() {
    std::string text;
    if (!std::getline(in_, text)) fail("header", "state file cut short");
    ++line_;
    return text;
  }
  // "key value..." with the expected key; returns the value part.
  std::string field(const std::string& key) {
    const std::string text = line();
    if (text.rfind(key + " ", 0) != 0) fail(key, "expected '" + key + " ...', got '" + text + "'");
    return text.substr(key.size() + 1);
  }
  template <typename T>
  T number(const std::string& key) {
    std::istringstream value(field(key));
    T result{};
    if (!(value >> result)) fail(key, "not a number");
    return result;
  }
  Pose2 pose(const std::string& key) {
    std::istringstream value(field(key));
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
    if (!(value >> x >> y >> theta)) fail(key, "expected x y theta");
    return {x, y, theta};
  }
  template <typename T>
  T get(const std::string& what) {
    T value{};
    if (!in_.read(reinterpret_cast<char*>(&value), sizeof(T))) fail(what, "state file cut short");
    return value;
  }
  void read_bytes(void* target, std::size_t bytes, const std::string& what) {
    if (!in_.read(static_cast<char*>(target), static_cast<std::streamsize>(bytes))) {
      fail(what, "state file cut short");
    }
  }
  bool at_end() { return in_.peek() == std::char_traits<char>::eof(); }
  // Throws unless `count` records of `bytes` each fit in what is left of the file (before
  // memory is set aside for them).
  void require_records(std::uint64_t count, std::uint64_t bytes, const std::string& what) {
    std::error_code error;
    const auto size = std::filesystem::file_size(path_, error);
    const auto at = static_cast<std::uint64_t>(in_.tellg());
    if (error || at > size || count > (size - at) / bytes) fail(what, "state file cut short");
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

}  // namespace

void write_slam_state(const std::filesystem::path& path, const SlamState& state) {
  // Tiles holding at least one observed cell, in a fixed order.
  std::vector<std::pair<Cell, std::array<CellValue, kTileSize * kTileSize>>> tiles;
  if (const auto bounds = state.grid.allocated_bounds()) {
    for (int ty = bounds->first.y >> OccupancyGrid::kTileBits;
         ty <= bounds->second.y >> OccupancyGrid::kTileBits; ++ty) {
      for (int tx = bounds->first.x >> OccupancyGrid::kTileBits;
           tx <= bounds->second.x >> OccupancyGrid::kTileBits; ++tx) {
        std::array<CellValue, kTileSize * kTileSize> cells{};
        bool any = false;
        for (int i = 0; i < kTileSize * kTileSize; ++i) {
          const Cell cell{tx * kTileSize + (i % kTileSize), ty * kTileSize + (i / kTileSize)};
          cells[static_cast<std::size_t>(i)] = state.grid.value(cell);
          any = any || cells[static_cast<std::size_t>(i)] != kUnknownCell;
        }
        if (any) tiles.push_back({{tx, ty}, cells});
      }
    }
  }
  AtomicFile file(path);
  std::ostream& out = file.stream();
  std::ostringstream resolution;
  resolution.precision(17);
  resolution << state.grid.resolution_m();
  out << kMagic << " " << SlamState::kVersion << "\n"
      << "resolution_m " << resolution.str() << "\n"
      << "motion_source " << state.motion_source << "\n"
      << "laser_sensor " << state.laser_sensor << "\n"
      << "scans " << state.scans << "\n"
      << "updates " << state.updates << "\n"
      << "pose " << pose_text(state.pose) << "\n"
      << "odometry " << (state.odometry ? pose_text(*state.odometry) : std::string("none")) << "\n"
      << "tiles " << tiles.size() << "\n"
      << "trajectory " << state.trajectory.size() << "\n"
      << "end\n";
  for (const auto& [tile, cells] : tiles) {
    put<std::int32_t>(out, tile.x);
    put<std::int32_t>(out, tile.y);
    out.write(reinterpret_cast<const char*>(cells.data()), sizeof(cells));
  }
  for (const auto& stamped : state.trajectory) {
    put(out, stamped.timestamp_s);
    put(out, stamped.pose.x());
    put(out, stamped.pose.y());
    put(out, stamped.pose.theta());
  }
  file.commit();
}

namespace {

// The map's tiles: index, then the cells row by row.
OccupancyGrid read_tiles(StateReader& reader, std::size_t tiles, const GridOptions& options) {
  OccupancyGrid grid(options);
  std::vector<CellValue> cells(static_cast<std::size_t>(kTileSize * kTileSize));
  Cell tile_min{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  Cell tile_max{std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};
  for (std::size_t t = 0; t < tiles; ++t) {
    const auto tx = reader.get<std::int32_t>("tiles");
    const auto ty = reader.get<std::int32_t>("tiles");
    // Cell indices are int: a tile beyond +-2^24 would overflow them (and is ~10^5 km away).
    constexpr std::int32_t kMaxTile = 1 << 24;
    if (tx < -kMaxTile || tx > kMaxTile || ty < -kMaxTile || ty > kMaxTile) {
      reader.fail("tiles", "tile index out of range");
    }
    // The grid's tile table spans the tiles' bounding box: a corrupt file with two tiles far
    // apart must not make it gigabytes. 2^24 tiles is a 13 km square at 5 cm.
    tile_min = {std::min(tile_min.x, tx), std::min(tile_min.y, ty)};
    tile_max = {std::max(tile_max.x, tx), std::max(tile_max.y, ty)};
    if (std::int64_t{tile_max.x - tile_min.x + 1} * (tile_max.y - tile_min.y + 1) > (1 << 24)) {
      reader.fail("tiles", "the tiles span more than 2^24 tiles");
    }
    reader.read_bytes(cells.data(), cells.size() * sizeof(CellValue), "tiles");
    const Cell low{tx * kTileSize, ty * kTileSize};
    grid.reserve(low, {low.x + kTileSize - 1, low.y + kTileSize - 1});
    for (int i = 0; i < kTileSize * kTileSize; ++i) {
      const CellValue value = cells[static_cast<std::size_t>(i)];
      if (value == kUnknownCell) continue;
      if ((value & kUpdateMarker) != 0) reader.fail("tiles", "corrupt cell value");
      grid.mutable_value({low.x + (i % kTileSize), low.y + (i / kTileSize)}) = value;
    }
  }
  return grid;
}

Trajectory read_trajectory(StateReader& reader, std::size_t poses) {
  Trajectory trajectory;
  trajectory.reserve(poses);
  for (std::size_t p = 0; p < poses; ++p) {
    const auto t = reader.get<double>("trajectory");
    const auto x = reader.get<double>("trajectory");
    const auto y = reader.get<double>("trajectory");
    const auto theta = reader.get<double>("trajectory");
    trajectory.push_back({t, {x, y, theta}});
  }
  return trajectory;
}

}  // namespace

SlamState read_slam_state(const std::filesystem::path& path) {
  StateReader reader(path);
  const std::string magic = reader.line();
  if (magic.rfind(std::string(kMagic) + " ", 0) != 0) {
    reader.fail("header", "not a laserslam state file");
  }
  const std::string version = magic.substr(std::strlen(kMagic) + 1);
  if (version != std::to_string(SlamState::kVersion)) {
    reader.fail("version", "state file version " + version + ", this laserslam reads version " +
                               std::to_string(SlamState::kVersion));
  }
  const auto resolution = reader.number<double>("resolution_m");
  if (!(resolution > 0.0 && resolution <= 10.0)) reader.fail("resolution_m", "out of range");
  GridOptions grid_options;
  grid_options.resolution_m = resolution;
  SlamState state;
  state.grid = OccupancyGrid(grid_options);
  state.file = path.string();
  state.motion_source = reader.field("motion_source");
  state.laser_sensor = reader.field("laser_sensor");
  state.scans = reader.number<std::size_t>("scans");
  state.updates = reader.number<std::size_t>("updates");
  state.pose = reader.pose("pose");
  if (const std::string text = reader.field("odometry"); text != "none") {
    std::istringstream value(text);
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
    if (!(value >> x >> y >> theta)) reader.fail("odometry", "expected x y theta or none");
    state.odometry = Pose2(x, y, theta);
  }
  const auto tiles = reader.number<std::size_t>("tiles");
  const auto poses = reader.number<std::size_t>("trajectory");
  if (reader.line() != "end") reader.fail("header", "expected 'end'");
  constexpr std::uint64_t kTileRecordBytes = 8 + sizeof(CellValue) * kTileSize * kTileSize;
  reader.require_records(tiles, kTileRecordBytes, "tiles");
  reader.require_records(poses, 4 * sizeof(double), "trajectory");
  state.grid = read_tiles(reader, tiles, grid_options);
  state.trajectory = read_trajectory(reader, poses);
  if (!reader.at_end()) reader.fail("trajectory", "unexpected data after the trajectory");
  return state;
}

}  // namespace laserslam

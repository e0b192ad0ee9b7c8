#include "laserslam/web/live_server.h"

#include <condition_variable>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "laserslam/common/error.h"
#include "laserslam/report/report_html.h"
#include "laserslam/report/report_json.h"
#include "laserslam/report/report_map.h"
#include "laserslam/web/http_library.h"

namespace laserslam {
namespace {

using TileKey = std::pair<int, int>;
constexpr std::size_t kMaxParticles = 1000;

nlohmann::json points_json(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const Eigen::Vector2d& p : points) list.push_back({rounded(p.x()), rounded(p.y())});
  return list;
}

// What every page is sent, built by the publisher thread from the frames.
struct LiveState {
  std::uint64_t sequence = 0;  // frames applied
  bool final = false;
  std::map<TileKey, std::pair<std::uint64_t, nlohmann::json>> tiles;  // version, tile
  std::vector<nlohmann::json> poses;                                  // [t, x, y, theta]
  std::uint64_t poses_epoch = 0;                     // bumped when a frame replaced the poses
  nlohmann::json latest = nlohmann::json::object();  // t, pose, particles, path, landmarks
  nlohmann::json map_meta = nlohmann::json::object();
};

// One page's connection: what it has been sent.
struct PageState {
  std::uint64_t sequence = 0;
  std::size_t poses = 0;
  std::uint64_t poses_epoch = 0;
  std::map<TileKey, std::uint64_t> tiles;
  bool final_sent = false;
};

}  // namespace

struct LiveServer::Impl {
  LiveFeed& feed;
  std::string page;
  httplib::Server server;
  int port = 0;
  std::thread listener;
  std::thread publisher;

  std::mutex mutex;
  std::condition_variable changed;
  LiveState state;
  bool stopping = false;
  std::size_t pages = 0;
  std::size_t pages_with_final = 0;
  std::uint64_t tile_version = 0;
  // The last map snapshot, kept so that its tiles' addresses stay meaningful (for_each_tile).
  std::shared_ptr<const OccupancyGrid> previous_map;
  std::map<TileKey, const OccupancyGrid::Tile*> previous_tiles;

  explicit Impl(LiveFeed& live_feed) : feed(live_feed) {}

  void apply_map(std::shared_ptr<const OccupancyGrid> snapshot,
                 const MapExportOptions& thresholds) {
    const OccupancyGrid& map = *snapshot;
    std::map<TileKey, const OccupancyGrid::Tile*> addresses;
    std::vector<std::pair<TileKey, nlohmann::json>> encoded;
    map.for_each_tile([&](int tx, int ty, const OccupancyGrid::Tile* tile) {
      const TileKey key{tx, ty};
      addresses[key] = tile;
      const auto before = previous_tiles.find(key);
      if (before == previous_tiles.end() || before->second != tile) {
        encoded.emplace_back(key, grid_tile_json(map, tx, ty, thresholds));
      }
    });
    // A tile the new map lacks (another particle became the best, one that never saw there)
    // is sent once more, all unknown, so that the page forgets it.
    for (const auto& entry : previous_tiles) {
      const TileKey& key = entry.first;
      if (addresses.count(key) == 0) {
        encoded.emplace_back(key, grid_tile_json(map, key.first, key.second, thresholds));
      }
    }
    const std::lock_guard lock(mutex);
    for (auto& [key, tile] : encoded) state.tiles[key] = {++tile_version, std::move(tile)};
    state.map_meta = {{"resolution_m", map.resolution_m()},
                      {"occupied_probability", thresholds.occupied_probability},
                      {"free_probability", thresholds.free_probability}};
    previous_tiles = std::move(addresses);
    previous_map = std::move(snapshot);
  }

  void apply(LiveFrame frame) {
    if (frame.map) apply_map(std::move(frame.map), frame.map_export);
    nlohmann::json particles = nlohmann::json::array();
    const std::size_t stride = std::max<std::size_t>(1, frame.particles.size() / kMaxParticles);
    for (std::size_t i = 0; i < frame.particles.size(); i += stride) {
      particles.push_back({rounded(frame.particles[i].x()), rounded(frame.particles[i].y())});
    }
    const std::lock_guard lock(mutex);
    if (frame.replaces_poses) {
      state.poses.clear();
      ++state.poses_epoch;
    }
    for (const StampedPose2& p : frame.poses) {
      state.poses.push_back({rounded(p.timestamp_s, 6), rounded(p.pose.x()), rounded(p.pose.y()),
                             rounded(p.pose.theta(), 5)});
    }
    state.latest["t"] = rounded(frame.timestamp_s, 3);
    if (frame.pose) {
      state.latest["pose"] = {rounded(frame.pose->x()), rounded(frame.pose->y()),
                              rounded(frame.pose->theta(), 5)};
    }
    state.latest["particles"] = std::move(particles);
    state.latest["path"] = points_json(frame.path);
    state.latest["landmarks"] = points_json(frame.landmarks);
    if (!frame.loop_closures.empty()) {
      nlohmann::json closures = nlohmann::json::array();
      for (const ReportEvent& closure : frame.loop_closures) {
        closures.push_back(report_event_json(closure));
      }
      state.latest["loop_closures"] = std::move(closures);
    }
    state.final = state.final || frame.final;
    ++state.sequence;
    changed.notify_all();
  }

  void publish() {
    while (true) {
      {
        const std::lock_guard lock(mutex);
        if (stopping) return;
      }
      if (std::optional<LiveFrame> frame = feed.wait_frame(std::chrono::milliseconds(200))) {
        apply(std::move(*frame));
      }
    }
  }

  // The next message for a page, or "" when nothing changed within the wait.
  std::string next_message(PageState& page_state) {
    std::unique_lock lock(mutex);
    changed.wait_for(lock, std::chrono::milliseconds(500),
                     [&] { return stopping || state.sequence > page_state.sequence; });
    if (state.sequence == page_state.sequence) return "";
    nlohmann::json message = state.latest;
    nlohmann::json tiles = nlohmann::json::array();
    for (const auto& [key, entry] : state.tiles) {
      std::uint64_t& sent = page_state.tiles[key];
      if (sent == entry.first) continue;
      sent = entry.first;
      tiles.push_back(entry.second);
    }
    if (!tiles.empty()) {
      message["map"] = state.map_meta;
      message["map"]["tiles"] = std::move(tiles);
    }
    if (page_state.poses_epoch != state.poses_epoch) {  // the page redraws the trajectory
      page_state.poses_epoch = state.poses_epoch;
      page_state.poses = 0;
      message["poses_reset"] = true;
    }
    message["poses"] = nlohmann::json(std::vector<nlohmann::json>(
        state.poses.begin() + static_cast<std::ptrdiff_t>(page_state.poses), state.poses.end()));
    page_state.poses = state.poses.size();
    page_state.sequence = state.sequence;
    message["final"] = state.final;
    if (state.final && !page_state.final_sent) {
      page_state.final_sent = true;
      ++pages_with_final;
      changed.notify_all();
    }
    return "data: " + message.dump() + "\n\n";
  }

  void stream(httplib::Response& response) {
    {
      const std::lock_guard lock(mutex);
      feed.set_pages(++pages);
      changed.notify_all();
    }
    auto page_state = std::make_shared<PageState>();
    response.set_header("Cache-Control", "no-cache");
    response.set_chunked_content_provider(
        "text/event-stream",
        [this, page_state](std::size_t, httplib::DataSink& sink) {
          const std::string message = next_message(*page_state);
          const std::string text = message.empty() ? std::string(": waiting\n\n") : message;
          if (!sink.write(text.data(), text.size())) return false;
          if (page_state->final_sent) sink.done();
          return true;
        },
        [this, page_state](bool) {
          const std::lock_guard lock(mutex);
          feed.set_pages(--pages);
          if (page_state->final_sent) --pages_with_final;
          changed.notify_all();
        });
  }
};

LiveServer::LiveServer(LiveFeed& feed, const std::string& title, const std::string& host, int port)
    : impl_(std::make_unique<Impl>(feed)) {
  impl_->page = report_page(title, {}, "/events");
  Impl& impl = *impl_;
  impl.server.Get("/", [&impl](const httplib::Request&, httplib::Response& response) {
    response.set_content(impl.page, "text/html; charset=utf-8");
  });
  impl.server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& response) {
    response.status = 204;
  });
  impl.server.Get("/events", [&impl](const httplib::Request&, httplib::Response& response) {
    impl.stream(response);
  });
  impl.port = port == 0 ? impl.server.bind_to_any_port(host)
                        : (impl.server.bind_to_port(host, port) ? port : -1);
  if (impl.port <= 0) {
    throw OutputError(host + ":" + std::to_string(port), "cannot listen there (in use?)");
  }
  impl.listener = std::thread([&impl] { impl.server.listen_after_bind(); });
  impl.publisher = std::thread([&impl] { impl.publish(); });
}

LiveServer::~LiveServer() {
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  impl_->publisher.join();
  impl_->server.stop();
  impl_->listener.join();
}

int LiveServer::port() const { return impl_->port; }

bool LiveServer::wait_for_page(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  return impl_->changed.wait_for(lock, timeout, [this] { return impl_->pages > 0; });
}

void LiveServer::drain(std::chrono::milliseconds timeout) {
  // The publisher applies the final frame first; then each page takes it.
  std::unique_lock lock(impl_->mutex);
  impl_->changed.wait_for(lock, timeout, [this] {
    return impl_->state.final && impl_->pages_with_final >= impl_->pages;
  });
}

}  // namespace laserslam

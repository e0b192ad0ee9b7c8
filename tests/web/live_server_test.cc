#include "laserslam/web/live_server.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "laserslam/web/http_library.h"

namespace laserslam {
namespace {

// The events a page receives, each parsed from its "data: " line.
std::vector<nlohmann::json> read_events(int port) {
  std::vector<nlohmann::json> events;
  std::string buffer;
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(std::chrono::seconds(20));
  client.Get("/events", [&](const char* data, std::size_t length) {
    buffer.append(data, length);
    for (std::size_t end = buffer.find("\n\n"); end != std::string::npos;
         end = buffer.find("\n\n")) {
      const std::string message = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      if (message.rfind("data: ", 0) == 0)
        events.push_back(nlohmann::json::parse(message.substr(6)));
    }
    return true;
  });
  return events;
}

LiveFrame frame_with(const OccupancyGrid& grid, double t) {
  LiveFrame frame;
  frame.timestamp_s = t;
  frame.pose = Pose2(t, 0.0, 0.0);
  frame.particles = {{t, 0.1, 0.5}, {t, -0.1, 0.5}};
  frame.map = std::make_shared<const OccupancyGrid>(grid);
  return frame;
}

TEST(LiveServer, SendsTheWholeMapOnceThenOnlyChangedTilesAndEndsWithTheFinalFrame) {
  LiveFeed feed(0.0);
  LiveServer server(feed, "test", "127.0.0.1", 0);
  std::vector<nlohmann::json> events;
  std::thread page([&] { events = read_events(server.port()); });
  ASSERT_TRUE(server.wait_for_page(std::chrono::seconds(10)));

  OccupancyGrid grid;
  grid.set_probability({0, 0}, 0.9);     // tile (0, 0)
  grid.set_probability({200, 70}, 0.1);  // tile (3, 1)
  feed.record_pose({0.0, Pose2()});
  feed.offer(frame_with(grid, 1.0));
  // Wait until the page has had the first frame, so that the second is a separate event.
  for (int i = 0; i < 200 && events.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  grid.set_probability({201, 70}, 0.9);  // changes tile (3, 1) only
  feed.finish(frame_with(grid, 2.0));
  server.drain(std::chrono::seconds(10));
  page.join();

  ASSERT_GE(events.size(), 2U);
  const nlohmann::json& first = events.front();
  ASSERT_TRUE(first.contains("map"));
  EXPECT_EQ(first["map"]["tiles"].size(), 2U);
  EXPECT_EQ(first["pose"][0], 1.0);
  EXPECT_EQ(first["particles"].size(), 2U);
  EXPECT_EQ(first["poses"].size(), 1U);  // the recorded pose
  const nlohmann::json& last = events.back();
  EXPECT_TRUE(last["final"].get<bool>());
  ASSERT_TRUE(last.contains("map"));
  ASSERT_EQ(last["map"]["tiles"].size(), 1U);
  EXPECT_EQ(last["map"]["tiles"][0]["x"], 3);
  EXPECT_EQ(last["map"]["tiles"][0]["y"], 1);
  EXPECT_EQ(last["pose"][0], 2.0);
}

TEST(LiveServer, ClearsATileTheNewMapLacks) {
  // When another particle becomes the best, its map may lack a tile the page was shown.
  LiveFeed feed(0.0);
  LiveServer server(feed, "test", "127.0.0.1", 0);
  std::vector<nlohmann::json> events;
  std::thread page([&] { events = read_events(server.port()); });
  ASSERT_TRUE(server.wait_for_page(std::chrono::seconds(10)));
  OccupancyGrid first;
  first.set_probability({0, 0}, 0.9);
  first.set_probability({200, 70}, 0.9);
  feed.offer(frame_with(first, 1.0));
  for (int i = 0; i < 200 && events.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  OccupancyGrid second;  // tile (3, 1) never allocated
  second.set_probability({0, 0}, 0.9);
  feed.finish(frame_with(second, 2.0));
  server.drain(std::chrono::seconds(10));
  page.join();
  ASSERT_GE(events.size(), 2U);
  const nlohmann::json& last = events.back();
  ASSERT_TRUE(last.contains("map"));
  bool cleared = false;
  for (const auto& tile : last["map"]["tiles"]) {
    if (tile["x"] == 3 && tile["y"] == 1) cleared = true;
  }
  EXPECT_TRUE(cleared);
}

TEST(LiveFeed, MergesThePosesOfAFrameTheServerHasNotTaken) {
  LiveFeed feed(0.0);
  feed.record_pose({1.0, Pose2()});
  feed.offer(LiveFrame{});
  feed.record_pose({2.0, Pose2()});
  feed.offer(LiveFrame{});
  const std::optional<LiveFrame> frame = feed.wait_frame(std::chrono::milliseconds(10));
  ASSERT_TRUE(frame);
  ASSERT_EQ(frame->poses.size(), 2U);
  EXPECT_EQ(frame->poses[0].timestamp_s, 1.0);
  EXPECT_EQ(frame->poses[1].timestamp_s, 2.0);
  EXPECT_FALSE(feed.wait_frame(std::chrono::milliseconds(1)));
}

TEST(LiveFeed, AFrameThatReplacesThePosesDropsThoseNotTakenAndStaysAReplacement) {
  // A back end moved the past: the whole trajectory supersedes the poses still waiting, and a
  // frame after it (before the server took it) adds to that trajectory.
  LiveFeed feed(0.0);
  feed.record_pose({1.0, Pose2()});
  feed.offer(LiveFrame{});
  feed.record_pose({2.0, Pose2()});
  LiveFrame whole;
  whole.poses = {{1.0, Pose2(0.5, 0.0, 0.0)}, {2.0, Pose2(1.0, 0.0, 0.0)}};
  whole.replaces_poses = true;
  whole.loop_closures.push_back({"loop_closure", 2.0, Pose2(), Pose2(), "", 1.0, true});
  feed.offer(std::move(whole));
  feed.record_pose({3.0, Pose2()});
  feed.offer(LiveFrame{});
  const std::optional<LiveFrame> frame = feed.wait_frame(std::chrono::milliseconds(10));
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->replaces_poses);
  ASSERT_EQ(frame->poses.size(), 3U);
  EXPECT_EQ(frame->poses[0].pose.x(), 0.5);
  EXPECT_EQ(frame->poses[2].timestamp_s, 3.0);
  EXPECT_EQ(frame->loop_closures.size(), 1U);  // kept from the superseded frame
}

TEST(LiveServer, TellsThePageToRedrawTheTrajectoryAndSendsTheLoopClosures) {
  LiveFeed feed(0.0);
  LiveServer server(feed, "test", "127.0.0.1", 0);
  std::vector<nlohmann::json> events;
  std::thread page([&] { events = read_events(server.port()); });
  ASSERT_TRUE(server.wait_for_page(std::chrono::seconds(10)));
  feed.record_pose({1.0, Pose2()});
  feed.record_pose({2.0, Pose2()});
  feed.offer(LiveFrame{});
  for (int i = 0; i < 200 && events.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  LiveFrame whole;
  whole.poses = {{1.0, Pose2(0.5, 0.0, 0.0)}, {2.0, Pose2(1.0, 0.0, 0.0)}};
  whole.replaces_poses = true;
  whole.loop_closures.push_back(
      {"loop_closure", 2.0, Pose2(1.0, 0.0, 0.0), Pose2(1.1, 0.0, 0.0), "", 0.2, false});
  feed.finish(std::move(whole));
  server.drain(std::chrono::seconds(10));
  page.join();
  ASSERT_GE(events.size(), 2U);
  EXPECT_FALSE(events.front().contains("poses_reset"));
  const nlohmann::json& last = events.back();
  EXPECT_TRUE(last["poses_reset"].get<bool>());
  ASSERT_EQ(last["poses"].size(), 2U);
  EXPECT_EQ(last["poses"][0][1], 0.5);
  ASSERT_EQ(last["loop_closures"].size(), 1U);
  EXPECT_EQ(last["loop_closures"][0]["kind"], "loop_closure");
  EXPECT_EQ(last["loop_closures"][0]["matched"][0], 1.1);
  EXPECT_FALSE(last["loop_closures"][0]["accepted"].get<bool>());
}

TEST(LiveFeed, IsDueOncePerPeriod) {
  LiveFeed feed(3600.0);
  EXPECT_TRUE(feed.due());
  feed.offer(LiveFrame{});
  EXPECT_FALSE(feed.due());
}

}  // namespace
}  // namespace laserslam

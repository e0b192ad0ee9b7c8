#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "laserslam/report/live_feed.h"
#include "laserslam/web/live_server.h"

namespace laserslam::cli {

// --serve PORT, --serve-host HOST, --serve-rate HZ, --serve-wait: the live page of a running
// job (slam, headslam, navigate), docs/report.md.
struct ServeArguments {
  int port = -1;  // -1: not serving
  std::string host = "127.0.0.1";
  double rate_hz = 10.0;
  bool wait_for_page = false;

  void add_to(CLI::App& command);
};

// The feed and its server for one run, when --serve was given; otherwise nothing.
class LiveSession {
 public:
  LiveSession(const ServeArguments& arguments, const std::string& title);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  LiveFeed* feed() { return feed_.get(); }
  // Sends the job's last frame and waits (at most 10 s) until the watching pages have it.
  void finish(LiveFrame frame);

 private:
  std::unique_ptr<LiveFeed> feed_;
  std::unique_ptr<LiveServer> server_;
};

}  // namespace laserslam::cli

#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "laserslam/report/live_feed.h"

namespace laserslam {

// `--serve PORT`: the live page of a running job. "/" is the report page in live mode, "/events"
// a server-sent event stream (text/event-stream) of its frames: each page first gets the whole
// map, then only the tiles that changed, the new poses, the particles and the plan. A thread of
// its own takes frames from the feed and encodes them, so the estimator only hands them over.
class LiveServer {
 public:
  // Binds at once (port 0: any free port); throws OutputError when the address is taken.
  LiveServer(LiveFeed& feed, const std::string& title, const std::string& host, int port);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  int port() const;
  // Waits until a page is connected (--serve-wait), at most `timeout`; true when one is.
  bool wait_for_page(std::chrono::milliseconds timeout);
  // After LiveFeed::finish(): waits until every connected page has the last frame, at most
  // `timeout`, so that a page that watched the run also shows its result.
  void drain(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace laserslam

#include "serve.h"

#include <cstdio>

#include "laserslam/common/error.h"

namespace laserslam::cli {

void ServeArguments::add_to(CLI::App& command) {
  command
      .add_option("--serve", port,
                  "Serve a live page of the run on this port (0: any free port); the URL is "
                  "printed on stderr")
      ->check(CLI::Range(0, 65535));
  command.add_option("--serve-host", host,
                     "Address the live page listens on (default 127.0.0.1, this machine only)");
  command.add_option("--serve-rate", rate_hz, "Live updates per second at most (default 10)")
      ->check(CLI::Range(0.1, 60.0));
  command.add_flag("--serve-wait", wait_for_page,
                   "Start the run only once a page is connected (at most 60 s)");
}

LiveSession::LiveSession(const ServeArguments& arguments, const std::string& title) {
  if (arguments.port < 0) return;
  feed_ = std::make_unique<LiveFeed>(1.0 / arguments.rate_hz);
  server_ = std::make_unique<LiveServer>(*feed_, title, arguments.host, arguments.port);
  std::fprintf(stderr, "laserslam: live page on http://%s:%d/\n", arguments.host.c_str(),
               server_->port());
  std::fflush(stderr);
  if (arguments.wait_for_page && !server_->wait_for_page(std::chrono::seconds(60))) {
    std::fprintf(stderr, "laserslam: no page connected within 60 s; running anyway\n");
  }
}

LiveSession::~LiveSession() = default;

void LiveSession::finish(LiveFrame frame) {
  if (!feed_) return;
  feed_->finish(std::move(frame));
  server_->drain(std::chrono::seconds(10));
}

}  // namespace laserslam::cli

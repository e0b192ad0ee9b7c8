#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace laserslam {

// `laserslam view`: serves a folder read-only over HTTP (cpp-httplib): GET and HEAD of the
// files below it (report.html, PNGs, metrics.json, ...), an index of its reports at "/", 403
// for a path that leaves the folder, 405 for any method that would change something.
class FolderServer {
 public:
  // Binds at once (port 0: any free port); throws OutputError when the address is taken.
  FolderServer(std::filesystem::path root, const std::string& host, int port);
  ~FolderServer();
  FolderServer(const FolderServer&) = delete;
  FolderServer& operator=(const FolderServer&) = delete;

  int port() const;
  void start();  // serves in a thread of its own
  void run();    // serves in this thread until stop()
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace laserslam

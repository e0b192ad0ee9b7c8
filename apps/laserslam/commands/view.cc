// laserslam view DIR [--port P] [--host H]: serves a folder of runs read-only over HTTP.
#include <cstdio>
#include <filesystem>

#include "cli.h"
#include "commands.h"
#include "laserslam/common/error.h"
#include "laserslam/web/folder_server.h"

namespace laserslam::cli {
namespace {

struct ViewArguments {
  std::string folder;
  int port = 8080;
  std::string host = "127.0.0.1";
};

}  // namespace

void add_view_command(CLI::App& app) {
  auto arguments = std::make_shared<ViewArguments>();
  CLI::App* command = app.add_subcommand(
      "view",
      "Serve a folder of runs (report.html, maps, metrics) read-only on http://127.0.0.1:PORT/ "
      "until interrupted");
  command->add_option("folder", arguments->folder, "Folder to serve")->required();
  command->add_option("--port", arguments->port, "TCP port (default 8080; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  command->add_option("--host", arguments->host,
                      "Address to listen on (default 127.0.0.1: this machine only)");
  command->callback([arguments] {
    if (!std::filesystem::is_directory(arguments->folder)) {
      throw InputError(arguments->folder, 0, "", "not a folder");
    }
    FolderServer server(arguments->folder, arguments->host, arguments->port);
    if (arguments->host != "127.0.0.1" && arguments->host != "localhost" &&
        arguments->host != "::1") {
      std::fprintf(stderr,
                   "laserslam: warning: listening on %s: other machines can read the folder\n",
                   arguments->host.c_str());
    }
    std::fprintf(stderr, "laserslam: serving %s on http://%s:%d/ (Ctrl-C stops)\n",
                 arguments->folder.c_str(), arguments->host.c_str(), server.port());
    std::fflush(stderr);
    server.run();
  });
}

}  // namespace laserslam::cli

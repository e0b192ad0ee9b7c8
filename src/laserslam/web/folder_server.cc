#include "laserslam/web/folder_server.h"

#include <fstream>
#include <sstream>
#include <thread>

#include "laserslam/common/error.h"
#include "laserslam/web/folder_files.h"
#include "laserslam/web/http_library.h"

namespace laserslam {

struct FolderServer::Impl {
  std::filesystem::path root;
  httplib::Server server;
  int port = 0;
  std::thread thread;
};

namespace {

void serve_file(const std::filesystem::path& root, const httplib::Request& request,
                httplib::Response& response) {
  const std::optional<std::filesystem::path> target = resolve_in_folder(root, request.path);
  if (!target) {
    response.status = 403;
    response.set_content("forbidden or not found: only files inside the served folder\n",
                         "text/plain");
    return;
  }
  std::filesystem::path file = *target;
  if (std::filesystem::is_directory(file)) {
    if (std::filesystem::exists(file / "report.html")) {
      file /= "report.html";
    } else {
      response.set_content(folder_index_html(std::filesystem::canonical(root), file),
                           "text/html; charset=utf-8");
      return;
    }
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    response.status = 404;
    return;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  response.set_content(contents.str(), content_type_for(file));
}

}  // namespace

FolderServer::FolderServer(std::filesystem::path root, const std::string& host, int port)
    : impl_(std::make_unique<Impl>()) {
  impl_->root = std::move(root);
  const std::filesystem::path& served = impl_->root;
  // Browsers ask for a favicon: no content rather than an error in the console.
  impl_->server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& response) {
    response.status = 204;
  });
  impl_->server.Get(".*", [&served](const httplib::Request& request, httplib::Response& response) {
    serve_file(served, request, response);
  });
  const auto refuse = [](const httplib::Request&, httplib::Response& response) {
    response.status = 405;
    response.set_header("Allow", "GET, HEAD");
  };
  impl_->server.Post(".*", refuse);
  impl_->server.Put(".*", refuse);
  impl_->server.Patch(".*", refuse);
  impl_->server.Delete(".*", refuse);
  impl_->port = port == 0 ? impl_->server.bind_to_any_port(host)
                          : (impl_->server.bind_to_port(host, port) ? port : -1);
  if (impl_->port <= 0) {
    throw OutputError(host + ":" + std::to_string(port), "cannot listen there (in use?)");
  }
}

FolderServer::~FolderServer() {
  stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int FolderServer::port() const { return impl_->port; }

void FolderServer::start() {
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
}

void FolderServer::run() { impl_->server.listen_after_bind(); }

void FolderServer::stop() { impl_->server.stop(); }

}  // namespace laserslam

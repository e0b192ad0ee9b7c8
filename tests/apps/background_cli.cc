#include "background_cli.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "laserslam/io/log_source.h"
#include "support/test_support.h"

namespace laserslam::testing {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

BackgroundCli::BackgroundCli(const std::vector<std::string>& arguments) {
  static int counter = 0;
  stderr_path_ =
      (std::filesystem::temp_directory_path() /
       ("laserslam-bg-" + std::to_string(::getpid()) + "-" + std::to_string(++counter) + ".err"))
          .string();
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe");
  const std::string program = cli_path().string();
  std::vector<std::string> argv_strings = {program};
  argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    const int err = ::open(stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(err, STDERR_FILENO);
    ::close(pipe_fds[0]);
    std::vector<char*> argv;
    for (auto& a : argv_strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    std::_Exit(127);
  }
  ::close(pipe_fds[1]);
  stdout_fd_ = pipe_fds[0];
}

BackgroundCli::~BackgroundCli() {
  if (!exit_code_) {
    ::kill(pid_, SIGKILL);
    wait(5.0);
  }
  ::close(stdout_fd_);
  std::filesystem::remove(stderr_path_);
}

std::optional<std::string> BackgroundCli::read_line(double timeout_s) {
  const double deadline = now_s() + timeout_s;
  for (;;) {
    const auto end = pending_.find('\n');
    if (end != std::string::npos) {
      std::string line = pending_.substr(0, end);
      pending_.erase(0, end + 1);
      return line;
    }
    const double left = deadline - now_s();
    if (left <= 0.0) return std::nullopt;
    pollfd entry{stdout_fd_, POLLIN, 0};
    if (::poll(&entry, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
    char buffer[4096];
    const ssize_t count = ::read(stdout_fd_, buffer, sizeof(buffer));
    if (count <= 0) return std::nullopt;
    pending_.append(buffer, static_cast<std::size_t>(count));
  }
}

void BackgroundCli::signal(int signal_number) { ::kill(pid_, signal_number); }

int BackgroundCli::wait(double timeout_s) {
  if (exit_code_) return *exit_code_;
  const double deadline = now_s() + timeout_s;
  int status = 0;
  while (::waitpid(pid_, &status, WNOHANG) == 0) {
    if (now_s() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return *exit_code_;
}

std::string BackgroundCli::error_output() const {
  std::ifstream file(stderr_path_);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

namespace {

std::string uri_after_at(BackgroundCli& emulator) {
  const auto line = emulator.read_line(60.0);
  if (!line) return {};
  const auto at = line->rfind(" at ");
  return at == std::string::npos ? std::string() : line->substr(at + 4);
}

}  // namespace

std::string served_uri(BackgroundCli& emulator) { return uri_after_at(emulator); }
std::string served_platform_uri(BackgroundCli& emulator) { return uri_after_at(emulator); }

std::vector<LaserScan> read_scans(const std::filesystem::path& path) {
  std::vector<LaserScan> scans;
  if (!std::filesystem::exists(path)) return scans;
  auto source = open_log(path.string());
  while (auto m = source->next()) {
    if (auto* scan = std::get_if<LaserScan>(&*m)) scans.push_back(*scan);
  }
  return scans;
}

}  // namespace laserslam::testing

#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam::testing {

// The laserslam CLI running in the background (an emulator, a live recording): its stdout read
// line by line, its stderr collected in a file, signals sent by pid.
class BackgroundCli {
 public:
  explicit BackgroundCli(const std::vector<std::string>& arguments);
  ~BackgroundCli();
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;

  // The next line of stdout, or nullopt after timeout_s or at its end.
  std::optional<std::string> read_line(double timeout_s);
  void signal(int signal_number);
  // Waits for the exit (SIGKILL after timeout_s); the exit code, or 128 + signal.
  int wait(double timeout_s);
  std::string error_output() const;

 private:
  int pid_ = -1;
  int stdout_fd_ = -1;
  std::string stderr_path_;
  std::string pending_;
  std::optional<int> exit_code_;
};

// The URI an emulator (`laserslam sim --serve`) prints first: "serving NAME as DEVICE at URI";
// empty when it printed nothing within 60 s.
std::string served_uri(BackgroundCli& emulator);
// The platform channel it prints next with --platform-port: "platform channel (...) at URI".
std::string served_platform_uri(BackgroundCli& emulator);
// The scans of a CARMEN log (none when it does not exist yet).
std::vector<LaserScan> read_scans(const std::filesystem::path& path);

}  // namespace laserslam::testing

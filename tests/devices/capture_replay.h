#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "laserslam/devices/fd_stream.h"

namespace laserslam::testing {

// One telegram of a recorded CoLa-B TCP session (sick-lms111-capture.pcapng.json.gz).
struct CapturedTelegram {
  double time_s = 0.0;
  std::vector<std::uint8_t> bytes;  // the whole frame as on the wire
  std::string type;                 // sRN, sAN, sSN, ...
  std::string name;                 // SetAccessMode, LMDscandata, ...
  bool from_device = false;         // answers and events (sRA/sWA/sAN/sEA/sSN/sFA)
};

// Reads the capture (gzip JSON of tcp.payload / tcp.time_relative entries).
std::vector<CapturedTelegram> load_cola_capture(const std::filesystem::path& path);

// Plays the device's side of a capture over loopback TCP to whoever connects: each request the
// client sends is answered with the answer the device gave to the same request in the capture,
// after the same delay; after the answer to "sEN LMDscandata 1" the captured scans follow at
// their recorded times. Requests the capture holds no answer to stay unanswered. All delays are
// multiplied by `time_scale` (1: the recorded timing).
class CaptureReplayServer {
 public:
  CaptureReplayServer(std::vector<CapturedTelegram> capture, double time_scale);
  ~CaptureReplayServer();
  int port() const { return listener_.port(); }
  // "<type> <name> <data as hex>" of every request the client sent, in order (after stop()).
  std::vector<std::string> requests();
  void stop();

 private:
  void run();
  void answer(const CapturedTelegram& request, std::vector<std::pair<double, std::size_t>>& due,
              double now);

  std::vector<CapturedTelegram> capture_;
  double time_scale_;
  TcpListener listener_;
  std::atomic<bool> stop_{false};
  std::vector<std::string> requests_;
  std::thread thread_;
};

}  // namespace laserslam::testing

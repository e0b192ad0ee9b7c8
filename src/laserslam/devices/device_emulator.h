#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "laserslam/devices/byte_stream.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/telegram_reader.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// The device's side of a protocol: answers a driver's requests and encodes scans as the device
// would send them. Pure state machines over bytes (a fuzz target can feed them requests); the
// EmulatorServer moves the bytes and keeps the time.
class DeviceProtocol {
 public:
  virtual ~DeviceProtocol() = default;
  virtual FrameMatch find_request(std::span<const std::uint8_t> bytes) const = 0;
  // The bytes to send back for one request frame (may be empty: no answer).
  virtual std::vector<std::uint8_t> answer(std::span<const std::uint8_t> request) = 0;
  // Whether the driver asked for continuous output.
  virtual bool streaming() const = 0;
  // The telegram of one scan at device time `device_s` (s since the device's start).
  virtual std::vector<std::uint8_t> scan_telegram(const LaserScan& scan, double device_s) = 0;
  // The newest scan, for devices that answer polls (sRN LMDscandata, GD).
  virtual void set_latest_scan(const LaserScan& scan, double device_s) = 0;
  // Serial line rate (bits/s) for pacing, or 0 for a network device.
  virtual int line_baud() const { return 0; }
  // From a scan's stamp (its first beam) to the moment its telegram leaves: the sweep the
  // device finishes first, as its driver assumes when it maps the device clock to the host's.
  virtual double sweep_delay_s() const { return 0.0; }
  // A new connection: forget what the last driver set up (a TCP device keeps its settings, a
  // serial one keeps its line rate; each protocol knows).
  virtual void new_session() {}
  // Whether a request asks for the newest scan (poll): the server brings it up to date first.
  virtual bool is_poll(std::span<const std::uint8_t> /*request*/) const { return false; }
  // A scan telegram made invalid the way line noise would (for the bad-checksum fault).
  virtual void corrupt(std::vector<std::uint8_t>& telegram) const = 0;
  // Bytes that belong to no telegram (for the garbage fault).
  virtual std::vector<std::uint8_t> garbage() const = 0;
};

// Faults the emulator injects (each test of the driver's robustness picks one).
struct EmulatorFaults {
  int drop_after_scans = 0;     // close the link halfway through scan telegram N (0: never)
  int corrupt_every = 0;        // every Nth scan telegram with a broken checksum
  int garbage_every = 0;        // bytes that belong to no telegram before every Nth scan
  int stall_after_scans = 0;    // after N scans send nothing (link kept open) ...
  double stall_s = 0.0;         // ... for this long
  double bytes_per_second = 0;  // a slow sender (0: as fast as the link takes)

  template <typename V>
  void visit(V& v) {
    v("drop_after_scans", drop_after_scans);
    v("corrupt_every", corrupt_every);
    v("garbage_every", garbage_every);
    v("stall_after_scans", stall_after_scans);
    v("stall_s", stall_s);
    v("bytes_per_second", bytes_per_second);
  }
  void validate() const;
};

struct EmulatorOptions {
  double time_scale = 1.0;  // > 1 serves faster than the device would (tests)
  EmulatorFaults faults;

  template <typename V>
  void visit(V& v) {
    v("time_scale", time_scale);
    v("faults", faults);
  }
  void validate() const;
};

struct EmulatorStatistics {
  std::size_t sessions = 0;
  std::size_t scans_sent = 0;
  std::size_t requests = 0;
};

// When a measurement passes the emulated device: its time on the device's clock (s since the
// first scan) and the host's (UNIX s) at that moment.
struct DeviceMoment {
  double device_s = 0.0;
  double host_s = 0.0;
};
// Sees what the served stream holds besides the telegrams: every non-scan measurement of the
// source (IMU, odometry, truth) when it falls due, and every scan just before its telegram is
// written. An IMU logger or a platform's command channel beside the scanner hangs on it.
using StreamTap = std::function<void(const Measurement&, const DeviceMoment&)>;
// For a source that moves only when told to (a platform in lock-step with its controller):
// whether its next measurement can be had now. Such a source is paced by itself: each scan is
// sent as soon as the source has it, not at its time stamp.
using SourceReady = std::function<bool()>;

// Serves the scans of a MeasurementSource (the simulator; non-scan measurements go to the tap,
// if any) through a DeviceProtocol at the scans' own times: the device clock starts with the
// first scan, and scans that fall due while no driver listens are lost, as with a real device.
class EmulatorServer {
 public:
  EmulatorServer(DeviceProtocol& protocol, MeasurementSource& scans, EmulatorOptions options);

  void set_tap(StreamTap tap) { tap_ = std::move(tap); }
  void set_pacing(SourceReady ready) { ready_ = std::move(ready); }

  // Computes the first scan before any driver connects (a simulator's first scan can take
  // seconds: worlds and rasters are built then), so that the first driver is not kept waiting.
  void prepare() { advance(steady_seconds()); }
  // Accepts drivers one after the other until `stop` or the source's end.
  void serve_tcp(TcpListener& listener, const std::atomic<bool>& stop);
  // One link that stays (a pseudo-terminal's master) until `stop` or the source's end.
  void serve_stream(ByteStream& stream, const std::atomic<bool>& stop);
  const EmulatorStatistics& statistics() const { return statistics_; }
  bool finished() const { return finished_; }

 private:
  enum class SessionEnd { kLinkClosed, kStopped, kSourceEnded, kDropped };
  SessionEnd session(ByteStream& stream, const std::atomic<bool>& stop);
  // Scans due at wall time `now` (steady s): advances the source; false at its end.
  bool advance(double now);
  double device_time(double now) const;
  void start_clock(double now);
  void update_latest(double now);
  // Sends the scans due; false when the session ends (drop fault).
  bool send_due_scans(ByteStream& stream, double now, bool can_drop_link);
  void write(ByteStream& stream, std::span<const std::uint8_t> bytes);
  double due_time(double timestamp_s) const;
  double send_time(double timestamp_s) const;
  DeviceMoment moment_of(double timestamp_s, double now) const;
  void tap_due_measurements(double now);

  DeviceProtocol* protocol_;
  MeasurementSource* source_;
  EmulatorOptions options_;
  EmulatorStatistics statistics_;
  StreamTap tap_;
  SourceReady ready_;
  std::optional<LaserScan> pending_;  // the next scan, not yet due
  std::deque<Measurement> tapped_;    // non-scan measurements before it, not yet due
  double first_scan_s_ = 0.0;         // its time stamp -> device time 0
  double wall_start_s_ = -1.0;        // steady time of device time 0 (-1: not started)
  double next_line_free_s_ = 0.0;     // serial pacing
  bool finished_ = false;
  std::size_t session_scans_ = 0;
  bool dropped_once_ = false;
  bool stalled_once_ = false;
  bool has_latest_ = false;
};

}  // namespace laserslam

#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <utility>

#include "laserslam/devices/cola_telegram.h"

namespace laserslam {

// Which clock stamps a live scan: the host's (UNIX seconds, the device's own time stamps mapped
// onto it by DeviceClock; for the LMS200, which has none, arrival minus transfer time) or the
// device's alone (seconds since its start: reproducible, what an emulator run is compared by).
enum class ScanClock { kHost, kDevice };

inline constexpr std::array<std::pair<ScanClock, std::string_view>, 2> enum_names(ScanClock) {
  return {{{ScanClock::kHost, "host"}, {ScanClock::kDevice, "device"}}};
}

inline constexpr std::array<std::pair<ColaFormat, std::string_view>, 2> enum_names(ColaFormat) {
  return {{{ColaFormat::kBinary, "binary"}, {ColaFormat::kAscii, "ascii"}}};
}

// How a DeviceSource reconnects: back-off doubling from initial to max delay.
struct ReconnectOptions {
  double initial_delay_s = 0.2;
  double max_delay_s = 5.0;
  int max_attempts = 0;          // failed connections in a row before giving up; 0: never
  double stall_timeout_s = 2.0;  // no scan for this long (and 10 scan periods): link lost

  template <typename V>
  void visit(V& v) {
    v("initial_delay_s", initial_delay_s);
    v("max_delay_s", max_delay_s);
    v("max_attempts", max_attempts);
    v("stall_timeout_s", stall_timeout_s);
  }
  void validate() const;
};

struct Lms1xxOptions {
  ColaFormat format = ColaFormat::kBinary;
  bool poll = false;  // sRN LMDscandata for every scan instead of sEN LMDscandata 1
  // SetAccessMode: user level 3 "Authorized client" and its default password hash (Telegram
  // Listing 4.1 "Log in": sMN SetAccessMode 03 F4724744).
  int user_level = 3;
  std::uint32_t password_hash = 0xF4724744;
  double range_min_m = 0.5;  // LMS1xx data sheet; TiM5xx: 0.05
  double range_max_m = 20.0;

  template <typename V>
  void visit(V& v) {
    v("format", format);
    v("poll", poll);
    v("user_level", user_level);
    v("password_hash", password_hash);
    v("range_min_m", range_min_m);
    v("range_max_m", range_max_m);
  }
  void validate() const;
};

struct Lms200Options {
  int baud = 38400;             // the rate to switch to (9600, 19200, 38400, 500000)
  int initial_baud = 9600;      // the LMS200's rate after power-on
  int address = 0;              // the LMS's address on the bus
  int angle_deg = 180;          // 100 or 180
  double resolution_deg = 0.5;  // 1, 0.5 or 0.25 (0.25 only with 100°)
  bool millimetres = true;      // mm mode (8 m range) or cm mode (80 m)

  template <typename V>
  void visit(V& v) {
    v("baud", baud);
    v("initial_baud", initial_baud);
    v("address", address);
    v("angle_deg", angle_deg);
    v("resolution_deg", resolution_deg);
    v("millimetres", millimetres);
  }
  void validate() const;
};

struct UrgOptions {
  int baud = 115200;       // serial (USB ignores it)
  bool three_char = true;  // MD (3-character, up to 262 m) or MS (2-character, up to 4 m)
  int cluster = 1;         // steps merged into one value
  bool sync_time = true;   // TM0/TM1/TM2 exchange at start

  template <typename V>
  void visit(V& v) {
    v("baud", baud);
    v("three_char", three_char);
    v("cluster", cluster);
    v("sync_time", sync_time);
  }
  void validate() const;
};

// Everything about talking to a live sensor (`device.*` options of record/slam/...).
struct DeviceOptions {
  ScanClock clock = ScanClock::kHost;
  double connect_timeout_s = 3.0;
  double answer_timeout_s = 2.0;  // for each start-up command
  ReconnectOptions reconnect;
  Lms1xxOptions lms1xx;
  Lms200Options lms200;
  UrgOptions urg;

  template <typename V>
  void visit(V& v) {
    v("clock", clock);
    v("connect_timeout_s", connect_timeout_s);
    v("answer_timeout_s", answer_timeout_s);
    v("reconnect", reconnect);
    v("lms1xx", lms1xx);
    v("lms200", lms200);
    v("urg", urg);
  }
  void validate() const;
};

}  // namespace laserslam

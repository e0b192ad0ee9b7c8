#pragma once

#include <cstdint>
#include <deque>

namespace laserslam {

// Undoes the wrap-around of a device counter of `bits` bits (LMS1xx: 32-bit µs, 71.6 min;
// SCIP: 24-bit ms, 4.66 h). Counters only move forwards; a step back of more than half the range
// is a wrap.
class CounterUnwrapper {
 public:
  explicit CounterUnwrapper(int bits) : range_(std::uint64_t{1} << bits) {}
  std::uint64_t unwrap(std::uint64_t raw);
  void reset() { started_ = false; }

 private:
  std::uint64_t range_;
  std::uint64_t last_raw_ = 0;
  std::uint64_t wraps_ = 0;
  bool started_ = false;
};

// Maps a device's clock onto the host's: offset = min over a window of (host arrival - device
// send time). A telegram can arrive late (transmission, scheduling) but never early, so the
// smallest difference is the one with the least delay; the window lets the estimate follow the
// drift between the two clocks. (The same idea as the URG's TM time adjustment, SCIP 2.0 §8.6,
// kept up to date with every scan.)
class DeviceClock {
 public:
  explicit DeviceClock(std::size_t window = 500) : window_(window) {}
  void observe(double device_s, double host_s);
  // Host time of a device time; the first observation must have been made.
  double to_host(double device_s) const;
  bool synchronised() const { return !differences_.empty(); }
  void reset() { differences_.clear(); }

 private:
  std::size_t window_;
  std::deque<double> differences_;
};

}  // namespace laserslam

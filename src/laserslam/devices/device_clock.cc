#include "laserslam/devices/device_clock.h"

#include <algorithm>

namespace laserslam {

std::uint64_t CounterUnwrapper::unwrap(std::uint64_t raw) {
  raw %= range_;
  if (started_ && raw < last_raw_ && last_raw_ - raw > range_ / 2) ++wraps_;
  started_ = true;
  last_raw_ = raw;
  return wraps_ * range_ + raw;
}

void DeviceClock::observe(double device_s, double host_s) {
  differences_.push_back(host_s - device_s);
  if (differences_.size() > window_) differences_.pop_front();
}

double DeviceClock::to_host(double device_s) const {
  return device_s + *std::min_element(differences_.begin(), differences_.end());
}

}  // namespace laserslam

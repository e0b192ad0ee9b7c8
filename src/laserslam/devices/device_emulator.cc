#include "laserslam/devices/device_emulator.h"

#include <chrono>
#include <thread>

#include "laserslam/common/validate.h"
#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr double kMaxLagS = 1.0;  // a scan later than this is dropped, not sent late

void sleep_s(double seconds) {
  if (seconds > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

}  // namespace

void EmulatorFaults::validate() const {
  require_non_negative(drop_after_scans, "drop_after_scans");
  require_non_negative(corrupt_every, "corrupt_every");
  require_non_negative(garbage_every, "garbage_every");
  require_non_negative(stall_after_scans, "stall_after_scans");
  require_non_negative(stall_s, "stall_s");
  require_non_negative(bytes_per_second, "bytes_per_second");
}

void EmulatorOptions::validate() const {
  require_positive(time_scale, "time_scale");
  validate_nested(faults, "faults");
}

EmulatorServer::EmulatorServer(DeviceProtocol& protocol, MeasurementSource& scans,
                               EmulatorOptions options)
    : protocol_(&protocol), source_(&scans), options_(options) {}

bool EmulatorServer::advance(double now) {
  tap_due_measurements(now);
  double computing_s = 0.0;
  while (!pending_) {
    if (ready_ && !ready_()) return false;  // a paced source: nothing yet, not the end
    const double start = steady_seconds();
    auto measurement = source_->next();
    computing_s += steady_seconds() - start;
    if (!measurement) {
      finished_ = true;
      return false;
    }
    if (auto* scan = std::get_if<LaserScan>(&*measurement)) {
      pending_ = std::move(*scan);
    } else if (tap_) {
      tapped_.push_back(std::move(*measurement));
    }
  }
  // A simulator slower than the device (a loaded machine, a sanitizer build) slows the device
  // down instead of making its scans late: the time spent computing the scan moves the clock.
  if (wall_start_s_ >= 0.0 && computing_s > 0.0 && !ready_) {
    const double late = steady_seconds() - due_time(pending_->timestamp_s);
    if (late > 0.0) wall_start_s_ += std::min(late, computing_s);
  }
  tap_due_measurements(now);
  return true;
}

void EmulatorServer::tap_due_measurements(double now) {
  while (wall_start_s_ >= 0.0 && !tapped_.empty() &&
         due_time(timestamp_of(tapped_.front())) <= now) {
    tap_(tapped_.front(), moment_of(timestamp_of(tapped_.front()), now));
    tapped_.pop_front();
  }
}

double EmulatorServer::due_time(double timestamp_s) const {
  if (ready_) return wall_start_s_;  // paced by the source: due as soon as it exists
  return wall_start_s_ + (timestamp_s - first_scan_s_) / options_.time_scale;
}

double EmulatorServer::send_time(double timestamp_s) const {
  if (ready_) return due_time(timestamp_s);
  return due_time(timestamp_s) + protocol_->sweep_delay_s() / options_.time_scale;
}

DeviceMoment EmulatorServer::moment_of(double timestamp_s, double now) const {
  const double due = std::min(now, due_time(timestamp_s));
  return {timestamp_s - first_scan_s_, host_seconds() - (steady_seconds() - due)};
}

double EmulatorServer::device_time(double now) const {
  return (now - wall_start_s_) * options_.time_scale;
}

void EmulatorServer::start_clock(double now) {
  if (wall_start_s_ < 0.0 && advance(now)) {
    first_scan_s_ = pending_->timestamp_s;
    wall_start_s_ = now;
  }
}

void EmulatorServer::update_latest(double now) {
  // The device measures whether or not anyone listens: due scans become the newest one.
  while (wall_start_s_ >= 0.0 && advance(now) &&
         (due_time(pending_->timestamp_s) <= now || !has_latest_)) {
    protocol_->set_latest_scan(*pending_, pending_->timestamp_s - first_scan_s_);
    has_latest_ = true;
    pending_.reset();
  }
}

void EmulatorServer::write(ByteStream& stream, std::span<const std::uint8_t> bytes) {
  const double rate = options_.faults.bytes_per_second;
  if (rate <= 0.0) {
    stream.write_all(bytes, 5.0);
    return;
  }
  constexpr double kStepS = 0.01;
  const auto chunk = static_cast<std::size_t>(std::max(1.0, rate * kStepS));
  for (std::size_t start = 0; start < bytes.size(); start += chunk) {
    stream.write_all(bytes.subspan(start, std::min(chunk, bytes.size() - start)), 5.0);
    sleep_s(static_cast<double>(std::min(chunk, bytes.size() - start)) / rate);
  }
}

bool EmulatorServer::send_due_scans(ByteStream& stream, double now, bool can_drop_link) {
  const EmulatorFaults& faults = options_.faults;
  while (advance(now) && send_time(pending_->timestamp_s) <= now) {
    const LaserScan scan = std::move(*pending_);
    pending_.reset();
    const double device_s = scan.timestamp_s - first_scan_s_;
    protocol_->set_latest_scan(scan, device_s);
    has_latest_ = true;
    const int baud = protocol_->line_baud();
    // Behind by more than kMaxLagS (a slow simulator, a stall): skip to the newest due scan,
    // as a device that measures on would; a busy serial line drops the scans it cannot carry.
    const bool newer_due = advance(now) && send_time(pending_->timestamp_s) <= now;
    const bool too_late = !ready_ && now - due_time(scan.timestamp_s) > kMaxLagS;
    if ((newer_due && too_late) || (baud > 0 && now < next_line_free_s_)) {
      continue;
    }
    if (tap_) tap_(scan, moment_of(scan.timestamp_s, now));
    std::vector<std::uint8_t> telegram = protocol_->scan_telegram(scan, device_s);
    const std::size_t number = statistics_.scans_sent + 1;
    if (faults.garbage_every > 0 && number % static_cast<std::size_t>(faults.garbage_every) == 0) {
      write(stream, protocol_->garbage());
    }
    if (faults.corrupt_every > 0 && number % static_cast<std::size_t>(faults.corrupt_every) == 0) {
      protocol_->corrupt(telegram);
    }
    if (faults.drop_after_scans > 0 && !dropped_once_ &&
        number == static_cast<std::size_t>(faults.drop_after_scans)) {
      dropped_once_ = true;
      write(stream, std::span(telegram).first(telegram.size() / 2));
      if (can_drop_link) return false;
      continue;  // a serial line cannot be "closed": the rest of this telegram is just lost
    }
    write(stream, telegram);
    ++statistics_.scans_sent;
    ++session_scans_;
    if (baud > 0) next_line_free_s_ = now + static_cast<double>(telegram.size()) * 10.0 / baud;
    if (faults.stall_after_scans > 0 && !stalled_once_ &&
        statistics_.scans_sent == static_cast<std::size_t>(faults.stall_after_scans)) {
      stalled_once_ = true;
      sleep_s(faults.stall_s);
      // The device kept measuring: what fell due meanwhile is late and gets dropped.
    }
  }
  return true;
}

EmulatorServer::SessionEnd EmulatorServer::session(ByteStream& stream,
                                                   const std::atomic<bool>& stop) {
  protocol_->new_session();
  session_scans_ = 0;
  TelegramReader reader(stream, [this](std::span<const std::uint8_t> bytes) {
    return protocol_->find_request(bytes);
  });
  const bool tcp = protocol_->line_baud() == 0;
  try {
    while (!stop) {
      if (auto request = reader.next(0.002)) {
        // On a serial line a request sent at another rate than the device's arrives as noise.
        const auto* line = dynamic_cast<const FdStream*>(&stream);
        const int driver_rate = line ? line->line_rate() : 0;
        if (!tcp && driver_rate > 0 && driver_rate != protocol_->line_baud()) continue;
        ++statistics_.requests;
        const double now = steady_seconds();
        if (protocol_->is_poll(*request)) {
          start_clock(now);
          update_latest(now);
        }
        const std::vector<std::uint8_t> answer = protocol_->answer(*request);
        if (!answer.empty()) write(stream, answer);
      }
      const double now = steady_seconds();
      if (protocol_->streaming()) {
        start_clock(now);
        if (!send_due_scans(stream, now, tcp)) return SessionEnd::kDropped;
      } else {
        update_latest(now);
      }
      if (finished_) return SessionEnd::kSourceEnded;
    }
  } catch (const DeviceError&) {
    return SessionEnd::kLinkClosed;
  }
  return SessionEnd::kStopped;
}

void EmulatorServer::serve_tcp(TcpListener& listener, const std::atomic<bool>& stop) {
  while (!stop && !finished_) {
    auto client = listener.accept(0.05);
    if (!client) {
      update_latest(steady_seconds());
      continue;
    }
    ++statistics_.sessions;
    session(*client, stop);
  }
}

void EmulatorServer::serve_stream(ByteStream& stream, const std::atomic<bool>& stop) {
  ++statistics_.sessions;
  while (!stop && !finished_) {
    if (session(stream, stop) == SessionEnd::kLinkClosed) sleep_s(0.05);
  }
}

}  // namespace laserslam

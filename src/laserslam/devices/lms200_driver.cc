#include "laserslam/devices/lms200_driver.h"

#include <cmath>

#include "laserslam/common/seconds_text.h"
#include "laserslam/devices/device_error.h"

namespace laserslam {

Lms200Driver::Lms200Driver(std::string path, DeviceOptions options, std::string name)
    : path_(std::move(path)), options_(options), name_(std::move(name)) {}

Lms200Telegram Lms200Driver::transact(const std::vector<std::uint8_t>& body, double timeout_s) {
  const auto address = static_cast<std::uint8_t>(options_.lms200.address);
  port_->write_all(encode_lms200_telegram(address, body), timeout_s);
  const double deadline = steady_seconds() + timeout_s;
  const std::uint8_t expected = lms200::answer_to(body[0]);
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) {
      throw DeviceError(name_ + ": no answer to command " + std::to_string(body[0]) + " within " +
                        seconds_text(timeout_s));
    }
    if (frame->size() == 1) {
      if ((*frame)[0] == kLms200Nak) {
        throw ProtocolError(name_ + ": the LMS refused command " + std::to_string(body[0]) +
                            " (NAK)");
      }
      continue;  // ACK: the answer follows
    }
    Lms200Telegram answer = parse_lms200_telegram(*frame, true);
    if (answer.command == expected) return answer;
    // B0h of a continuous output still running, or an answer to an earlier request.
  }
}

void Lms200Driver::expect_mode_accepted(std::uint8_t mode) {
  const Lms200Telegram answer = transact(lms200_mode_request(mode), options_.answer_timeout_s);
  if (answer.data.empty() || answer.data[0] != 0) {
    throw ProtocolError(name_ + ": operating mode " + std::to_string(mode) + " not accepted");
  }
}

void Lms200Driver::switch_rate() {
  // After a power-on the LMS talks at 9600 baud; after an earlier session it may still be at the
  // target rate. Ask for the status at the target rate first.
  const int target = options_.lms200.baud;
  port_->set_baud(target);
  try {
    transact({lms200::kRequestStatus}, 0.3);
    return;
  } catch (const DeviceError&) {
    reader_->clear();
  }
  port_->set_baud(options_.lms200.initial_baud);
  if (target != options_.lms200.initial_baud) {
    expect_mode_accepted(*lms200_baud_mode(target));
    port_->set_baud(target);
  }
  transact({lms200::kRequestStatus}, options_.answer_timeout_s);
}

void Lms200Driver::set_units() {
  Lms200Telegram configuration =
      transact({lms200::kRequestConfiguration}, options_.answer_timeout_s);
  if (configuration.data.size() <= lms200::kUnitsByte) {
    throw ProtocolError(name_ + ": configuration block too short");
  }
  const std::uint8_t unit = options_.lms200.millimetres ? 1 : 0;
  if (configuration.data[lms200::kUnitsByte] == unit) return;
  configuration.data[lms200::kUnitsByte] = unit;
  std::vector<std::uint8_t> body = {lms200::kConfigure};
  body.insert(body.end(), configuration.data.begin(), configuration.data.end());
  // Writing the configuration takes the LMS a while (EEPROM).
  const Lms200Telegram answer = transact(body, 3.0 * options_.answer_timeout_s);
  if (answer.data.empty() || answer.data[0] != 1) {
    throw ProtocolError(name_ + ": configuration (unit) not accepted");
  }
}

void Lms200Driver::set_variant() {
  const int resolution = static_cast<int>(std::lround(options_.lms200.resolution_deg * 100.0));
  const Lms200Telegram answer = transact(
      lms200_variant_request(options_.lms200.angle_deg, resolution), options_.answer_timeout_s);
  if (answer.data.empty() || answer.data[0] != 1) {
    throw ProtocolError(name_ + ": variant " + std::to_string(options_.lms200.angle_deg) +
                        " deg / " + std::to_string(resolution) + " not accepted");
  }
  // 75 Hz rotation; finer than 1° needs interlaced rotations (0.5°: 2, 0.25°: 4).
  scan_period_s_ = (100.0 / resolution) / 75.0;
}

void Lms200Driver::start() {
  port_ = std::make_unique<SerialPort>(path_, options_.lms200.initial_baud);
  reader_ = std::make_unique<TelegramReader>(*port_, find_lms200_frame);
  reader_->set_problem_callback([this](const std::string& problem) { warn(problem); });
  info_ = DeviceInfo{};
  info_.model = "SICK LMS200";
  switch_rate();
  info_.details["baud"] = std::to_string(options_.lms200.baud);
  expect_mode_accepted(lms200::kModeInstallation);
  set_units();
  set_variant();
  expect_mode_accepted(lms200::kModeContinuous);
  first_arrival_s_ = 0.0;
}

std::optional<LaserScan> Lms200Driver::next_scan(double timeout_s) {
  const double deadline = steady_seconds() + timeout_s;
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) return std::nullopt;
    if (frame->size() == 1) continue;
    const Lms200Telegram telegram = parse_lms200_telegram(*frame, true);
    if (telegram.command != lms200::kMeasuredValues) continue;
    LaserScan scan;
    try {
      scan = laser_scan_from_lms200(parse_lms200_measured_values(telegram.data),
                                    options_.lms200.angle_deg);
    } catch (const ProtocolError& error) {
      warn(std::string("dropped a malformed B0h telegram: ") + error.what());
      continue;
    }
    // No device time stamps: the scan ended when its telegram started down the line.
    const double arrival = host_seconds() - (steady_seconds() - reader_->last_frame_time_s());
    const double transfer_s = frame->size() * 10.0 / options_.lms200.baud;
    last_arrival_s_ = arrival;
    if (first_arrival_s_ == 0.0) first_arrival_s_ = arrival;
    scan.timestamp_s = arrival - transfer_s;
    if (options_.clock == ScanClock::kDevice) scan.timestamp_s -= first_arrival_s_;
    return scan;
  }
}

void Lms200Driver::stop() noexcept {
  if (!port_) return;
  try {
    expect_mode_accepted(lms200::kModeOnRequest);
    if (options_.lms200.baud != options_.lms200.initial_baud) {
      expect_mode_accepted(*lms200_baud_mode(options_.lms200.initial_baud));
    }
  } catch (const std::exception&) {
    // Best effort: the LMS may be gone.
  }
  reader_.reset();
  port_.reset();
}

}  // namespace laserslam

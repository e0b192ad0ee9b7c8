#include "laserslam/devices/platform_protocol.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::size_t kMaxLineBytes = 512;
constexpr std::string_view kGreeting = "laserslam-platform";
constexpr int kVersion = 1;

std::string number(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof(text), value);
  return error == std::errc() ? std::string(text, end) : std::string("nan");
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (start <= line.size()) {
    const std::size_t end = std::min(line.find(' ', start), line.size());
    fields.push_back(line.substr(start, end - start));
    start = end + 1;
  }
  return fields;
}

class Fields {
 public:
  Fields(std::string_view line, std::size_t expected) : fields_(split(line)) {
    if (fields_.size() != expected) {
      throw ProtocolError("platform: '" + std::string(fields_.front()) + "' needs " +
                          std::to_string(expected - 1) + " fields, got " +
                          std::to_string(fields_.size() - 1));
    }
  }
  std::string_view text(std::size_t i) const { return fields_[i]; }
  double real(std::size_t i) const {
    double value = 0.0;
    const std::string_view f = fields_[i];
    const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), value);
    if (error != std::errc() || end != f.data() + f.size() || !std::isfinite(value)) {
      throw ProtocolError("platform: field " + std::to_string(i) + " of '" +
                          std::string(fields_.front()) + "' is not a finite number: '" +
                          std::string(f) + "'");
    }
    return value;
  }
  std::size_t count(std::size_t i) const {
    const double value = real(i);
    if (value < 0.0 || value != std::floor(value) || value > 1e15) {
      throw ProtocolError("platform: field " + std::to_string(i) + " must be a count");
    }
    return static_cast<std::size_t>(value);
  }

 private:
  std::vector<std::string_view> fields_;
};

ScanClock clock_named(std::string_view name) {
  if (name == "host") return ScanClock::kHost;
  if (name == "device") return ScanClock::kDevice;
  throw ProtocolError("platform: unknown clock '" + std::string(name) + "'");
}

PlatformHello parse_hello(const Fields& f) {
  if (f.text(1) != kGreeting || f.text(2) != std::to_string(kVersion)) {
    throw ProtocolError("platform: not a laserslam-platform 1 greeting");
  }
  PlatformHello hello;
  if (f.text(3) != "lockstep" && f.text(3) != "realtime") {
    throw ProtocolError("platform: unknown mode '" + std::string(f.text(3)) + "'");
  }
  hello.lock_step = f.text(3) == "lockstep";
  hello.control_period_s = f.real(4);
  if (hello.control_period_s <= 0.0) throw ProtocolError("platform: period must be > 0");
  hello.clock = clock_named(f.text(5));
  return hello;
}

}  // namespace

std::string encode_platform_message(const PlatformMessage& message) {
  std::string line;
  if (const auto* hello = std::get_if<PlatformHello>(&message)) {
    line = "HELLO " + std::string(kGreeting) + " " + std::to_string(kVersion) +
           (hello->lock_step ? " lockstep " : " realtime ") + number(hello->control_period_s) +
           (hello->clock == ScanClock::kHost ? " host" : " device");
  } else if (const auto* command = std::get_if<VelocityCommand>(&message)) {
    line = "VEL " + number(command->speed_mps) + " " + number(command->turn_rate_radps);
  } else if (const auto* odometry = std::get_if<Odometry>(&message)) {
    line = "ODOM " + number(odometry->timestamp_s) + " " + number(odometry->pose.x()) + " " +
           number(odometry->pose.y()) + " " + number(odometry->pose.theta()) + " " +
           number(odometry->translational_velocity_mps) + " " +
           number(odometry->rotational_velocity_radps);
  } else if (const auto* truth = std::get_if<PlatformTruth>(&message)) {
    line = "TRUTH " + number(truth->timestamp_s) + " " + number(truth->pose.x()) + " " +
           number(truth->pose.y()) + " " + number(truth->pose.theta()) + " " +
           std::to_string(truth->collisions) + " " + number(truth->path_length_m);
  } else if (const auto* error = std::get_if<PlatformError>(&message)) {
    line = "ERR " + error->text;
    std::replace(line.begin(), line.end(), '\n', ' ');
  }
  return line + "\n";
}

PlatformMessage parse_platform_message(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  // Text only: a control byte (a second line, a terminal escape) never reaches a message.
  const auto control = std::find_if(line.begin(), line.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (control != line.end()) {
    char text[80];
    std::snprintf(text, sizeof(text), "platform: control byte 0x%02x at column %zu of a line",
                  static_cast<unsigned>(static_cast<unsigned char>(*control)),
                  static_cast<std::size_t>(control - line.begin()) + 1);
    throw ProtocolError(text);
  }
  const std::string_view type = line.substr(0, line.find(' '));
  if (type == "ERR") return PlatformError{std::string(line.substr(std::min(line.size(), 4ul)))};
  if (type == "HELLO") return parse_hello(Fields(line, 6));
  if (type == "VEL") {
    const Fields f(line, 3);
    return VelocityCommand{f.real(1), f.real(2)};
  }
  if (type == "ODOM") {
    const Fields f(line, 7);
    return Odometry{f.real(1), Pose2(f.real(2), f.real(3), f.real(4)), f.real(5), f.real(6)};
  }
  if (type == "TRUTH") {
    const Fields f(line, 7);
    return PlatformTruth{f.real(1), Pose2(f.real(2), f.real(3), f.real(4)), f.count(5), f.real(6)};
  }
  throw ProtocolError("platform: unknown message '" + std::string(type.substr(0, 40)) + "'");
}

FrameMatch find_platform_line(std::span<const std::uint8_t> bytes) {
  FrameMatch match;
  const auto end = std::find(bytes.begin(), bytes.end(), std::uint8_t{'\n'});
  const auto length = static_cast<std::size_t>(end - bytes.begin());
  if (end == bytes.end()) {
    if (bytes.size() > kMaxLineBytes) {
      match.status = FrameMatch::Status::kCorrupt;
      match.length = bytes.size();
      match.error = "platform: a line longer than 512 bytes";
    }
    return match;
  }
  match.status = FrameMatch::Status::kFrame;
  match.length = length + 1;
  return match;
}

}  // namespace laserslam

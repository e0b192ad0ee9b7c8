// Sensor telegram decoders (devices/): byte 0 picks the protocol, the rest is what the device
// sent. The frame finder runs on the bytes and a whole frame it finds goes to the decoder; the
// decoders also get the raw bytes (they must take any). ProtocolError is the answer to bad bytes.
// Protocol 4 is laserslam's platform channel (devices/platform_protocol.h): its line finder, then
// the line parser.
#include <string>
#include <vector>

#include "fuzz/support/fuzz_support.h"
#include "laserslam/devices/cola_telegram.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/lmd_scandata.h"
#include "laserslam/devices/lms200_messages.h"
#include "laserslam/devices/lms200_telegram.h"
#include "laserslam/devices/platform_protocol.h"
#include "laserslam/devices/scip_protocol.h"

namespace laserslam::fuzz {
namespace {

using Bytes = std::span<const std::uint8_t>;

template <typename Decode>
void decode_or_reject(Decode&& decode) {
  try {
    decode();
  } catch (const ProtocolError& error) {
    check_error_message(error);
  }
}

Bytes frame_of(Bytes bytes, const FrameMatch& match) {
  return bytes.subspan(match.skipped, match.length);
}

void lms200(Bytes bytes) {
  const FrameMatch match = find_lms200_frame(bytes);
  if (match.status == FrameMatch::Status::kFrame && match.skipped + match.length <= bytes.size()) {
    decode_or_reject([&] {
      const Lms200Telegram telegram = parse_lms200_telegram(frame_of(bytes, match), true);
      (void)parse_lms200_measured_values(telegram.data);
    });
  }
  decode_or_reject([&] { (void)parse_lms200_measured_values(bytes); });
}

void cola(Bytes bytes, ColaFormat format) {
  const FrameMatch match =
      format == ColaFormat::kBinary ? find_cola_b_frame(bytes) : find_cola_a_frame(bytes);
  if (match.status == FrameMatch::Status::kFrame && match.skipped + match.length <= bytes.size()) {
    decode_or_reject([&] {
      (void)parse_lmd_scandata(cola_frame_payload(format, frame_of(bytes, match)), format);
    });
  }
  decode_or_reject([&] { (void)parse_lmd_scandata(bytes, format); });
}

void scip(Bytes bytes) {
  const FrameMatch match = find_scip_message(bytes);
  if (match.status == FrameMatch::Status::kFrame && match.skipped + match.length <= bytes.size()) {
    decode_or_reject([&] {
      const ScipMessage message = parse_scip_message(frame_of(bytes, match));
      (void)scip_fields(message);
      (void)parse_scip_scan(message);
    });
  }
  decode_or_reject([&] {
    (void)parse_scip_scan_request({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  });
}

void platform(Bytes bytes) {
  const FrameMatch match = find_platform_line(bytes);
  if (match.status == FrameMatch::Status::kFrame && match.skipped + match.length <= bytes.size()) {
    const Bytes line = frame_of(bytes, match);
    decode_or_reject([&] {
      (void)parse_platform_message(
          {reinterpret_cast<const char*>(line.data()), line.empty() ? 0 : line.size() - 1});
    });
  }
  decode_or_reject([&] {
    (void)parse_platform_message({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  });
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  const auto add = [&](std::uint8_t protocol, const std::vector<std::uint8_t>& bytes) {
    seeds.add(
        "protocol" + std::to_string(protocol) + "_" + std::to_string(seeds.count()),
        std::string(1, static_cast<char>(protocol)) + std::string(bytes.begin(), bytes.end()));
  };
  add(0, lms200_mode_request(0x24));
  add(0, lms200_variant_request(180, 50));
  LmdScanData scan;
  for (const ColaFormat format : {ColaFormat::kBinary, ColaFormat::kAscii}) {
    add(format == ColaFormat::kBinary ? 1 : 2,
        encode_cola_frame(format, encode_lmd_scandata(scan, format)));
  }
  const std::string scip = encode_scip_scan_request({});
  add(3, std::vector<std::uint8_t>(scip.begin(), scip.end()));
  for (const PlatformMessage& message :
       {PlatformMessage(PlatformHello{true, 0.1, ScanClock::kDevice}),
        PlatformMessage(VelocityCommand{0.5, -0.25}),
        PlatformMessage(Odometry{12.3, Pose2(1.5, -2.0, 0.75), 0.8, 0.125}),
        PlatformMessage(PlatformTruth{12.3, Pose2(1.5, -2.0, 0.75), 1, 4.5}),
        PlatformMessage(PlatformError{"unknown command"})}) {
    const std::string line = encode_platform_message(message);
    add(4, std::vector<std::uint8_t>(line.begin(), line.end()));
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  if (size == 0) return 0;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  switch (data[0] % 5) {
    case 0:
      fuzz::lms200(bytes);
      break;
    case 1:
      fuzz::cola(bytes, ColaFormat::kBinary);
      break;
    case 2:
      fuzz::cola(bytes, ColaFormat::kAscii);
      break;
    case 3:
      fuzz::scip(bytes);
      break;
    default:
      fuzz::platform(bytes);
      break;
  }
  return 0;
}

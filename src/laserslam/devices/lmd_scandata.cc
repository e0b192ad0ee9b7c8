#include "laserslam/devices/lmd_scandata.h"

#include <cmath>
#include <numbers>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::size_t kMaxValues = 16384;  // LMS5xx: 1141 per channel; more is garbage

LmdChannel read_channel(ColaReader& reader, bool sixteen_bit) {
  LmdChannel channel;
  channel.content = reader.fixed_string(5);
  channel.scale_factor = reader.f32();
  channel.scale_offset = reader.f32();
  channel.start_angle_1e4deg = reader.i32();
  channel.angular_step_1e4deg = reader.u16();
  const std::uint16_t count = reader.u16();
  if (count > kMaxValues) throw ProtocolError("LMDscandata: " + std::to_string(count) + " values");
  channel.values.reserve(count);
  for (std::uint16_t i = 0; i < count; ++i) {
    channel.values.push_back(sixteen_bit ? reader.u16() : reader.u8());
  }
  return channel;
}

void write_channel(ColaWriter& writer, const LmdChannel& channel, bool sixteen_bit) {
  writer.fixed_string(channel.content)
      .f32(channel.scale_factor)
      .f32(channel.scale_offset)
      .i32(channel.start_angle_1e4deg)
      .u16(channel.angular_step_1e4deg)
      .u16(static_cast<std::uint16_t>(channel.values.size()));
  for (const std::uint16_t value : channel.values) {
    sixteen_bit ? writer.u16(value) : writer.u8(static_cast<std::uint8_t>(value));
  }
}

void read_header(ColaReader& reader, LmdScanData& scan) {
  scan.version = reader.u16();
  scan.device_number = reader.u16();
  scan.serial_number = reader.u32();
  scan.device_status = static_cast<std::uint16_t>(reader.u8() << 8);
  scan.device_status = static_cast<std::uint16_t>(scan.device_status | reader.u8());
  scan.telegram_counter = reader.u16();
  scan.scan_counter = reader.u16();
  scan.time_since_startup_us = reader.u32();
  scan.time_of_transmission_us = reader.u32();
  scan.digital_inputs = static_cast<std::uint16_t>(reader.u8() << 8);
  scan.digital_inputs = static_cast<std::uint16_t>(scan.digital_inputs | reader.u8());
  scan.digital_outputs = static_cast<std::uint16_t>(reader.u8() << 8);
  scan.digital_outputs = static_cast<std::uint16_t>(scan.digital_outputs | reader.u8());
  scan.reserved = reader.u16();
  scan.scan_frequency_1e2hz = reader.u32();
  scan.measurement_frequency_1e2hz = reader.u32();
}

// Position, name, comment, time and event blocks, each behind a 16-bit "present" flag.
void read_trailer(ColaReader& reader, LmdScanData& scan) {
  if (reader.at_end()) return;  // some firmware ends after the channels
  if (reader.u16() != 0) {      // position: x, y, z, rotation x, y, z (reals), rotation type
    for (int i = 0; i < 6; ++i) reader.f32();
    reader.u8();
  }
  if (reader.at_end()) return;
  if (reader.u16() != 0) {
    const std::uint8_t length = reader.u8();
    scan.device_name = reader.fixed_string(length);
  }
  if (reader.at_end()) return;
  if (reader.u16() != 0) {
    const std::uint8_t length = reader.u8();
    scan.comment = reader.fixed_string(length);
  }
  if (reader.at_end()) return;
  if (reader.u16() != 0) {
    LmdTime time;
    time.year = reader.u16();
    time.month = reader.u8();
    time.day = reader.u8();
    time.hour = reader.u8();
    time.minute = reader.u8();
    time.second = reader.u8();
    time.microsecond = reader.u32();
    scan.time = time;
  }
  // The event block (flag, FDIN, encoder position, time, angle) is not used.
}

}  // namespace

const LmdChannel* LmdScanData::channel(const std::string& content) const {
  for (const auto* list : {&channels_16bit, &channels_8bit}) {
    for (const auto& c : *list) {
      if (c.content == content) return &c;
    }
  }
  return nullptr;
}

LmdScanData parse_lmd_scandata(std::span<const std::uint8_t> payload, ColaFormat format) {
  ColaReader reader(payload, format);
  const std::string type = reader.word();
  const std::string name = reader.word();
  if ((type != "sSN" && type != "sRA") || name != "LMDscandata") {
    throw ProtocolError("not an LMDscandata telegram: " + type + " " + name);
  }
  LmdScanData scan;
  read_header(reader, scan);
  const std::uint16_t encoders = reader.u16();
  if (encoders > 3) throw ProtocolError("LMDscandata: " + std::to_string(encoders) + " encoders");
  for (std::uint16_t i = 0; i < encoders; ++i) {
    const std::uint32_t position = reader.u32();
    scan.encoders.emplace_back(position, reader.u16());
  }
  for (bool sixteen_bit : {true, false}) {
    const std::uint16_t channels = reader.u16();
    if (channels > 10)
      throw ProtocolError("LMDscandata: " + std::to_string(channels) + " channels");
    auto& list = sixteen_bit ? scan.channels_16bit : scan.channels_8bit;
    for (std::uint16_t i = 0; i < channels; ++i) list.push_back(read_channel(reader, sixteen_bit));
  }
  read_trailer(reader, scan);
  return scan;
}

std::vector<std::uint8_t> encode_lmd_scandata(const LmdScanData& scan, ColaFormat format,
                                              const std::string& type) {
  ColaWriter writer(format, type, "LMDscandata");
  writer.u16(scan.version).u16(scan.device_number).u32(scan.serial_number);
  writer.u8(static_cast<std::uint8_t>(scan.device_status >> 8))
      .u8(static_cast<std::uint8_t>(scan.device_status));
  writer.u16(scan.telegram_counter).u16(scan.scan_counter);
  writer.u32(scan.time_since_startup_us).u32(scan.time_of_transmission_us);
  writer.u8(static_cast<std::uint8_t>(scan.digital_inputs >> 8))
      .u8(static_cast<std::uint8_t>(scan.digital_inputs));
  writer.u8(static_cast<std::uint8_t>(scan.digital_outputs >> 8))
      .u8(static_cast<std::uint8_t>(scan.digital_outputs));
  writer.u16(scan.reserved).u32(scan.scan_frequency_1e2hz).u32(scan.measurement_frequency_1e2hz);
  writer.u16(static_cast<std::uint16_t>(scan.encoders.size()));
  for (const auto& [position, speed] : scan.encoders) writer.u32(position).u16(speed);
  writer.u16(static_cast<std::uint16_t>(scan.channels_16bit.size()));
  for (const auto& channel : scan.channels_16bit) write_channel(writer, channel, true);
  writer.u16(static_cast<std::uint16_t>(scan.channels_8bit.size()));
  for (const auto& channel : scan.channels_8bit) write_channel(writer, channel, false);
  writer.u16(0);  // no position
  writer.u16(scan.device_name ? 1 : 0);
  if (scan.device_name) {
    writer.u8(static_cast<std::uint8_t>(scan.device_name->size())).fixed_string(*scan.device_name);
  }
  writer.u16(0);  // no comment
  writer.u16(scan.time ? 1 : 0);
  if (scan.time) {
    const LmdTime& t = *scan.time;
    writer.u16(t.year).u8(t.month).u8(t.day).u8(t.hour).u8(t.minute).u8(t.second).u32(
        t.microsecond);
  }
  writer.u16(0);  // no event
  return writer.payload();
}

LaserScan laser_scan_from_lmd(const LmdScanData& scan, const LmdScanGeometry& geometry) {
  const LmdChannel* distance = scan.channel("DIST1");
  if (distance == nullptr) throw ProtocolError("LMDscandata without a DIST1 channel");
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  LaserScan out;
  out.sensor = "lms1xx";
  out.angle_min_rad = (distance->start_angle_1e4deg / 1e4 + kSickAngleToScanFrameDeg) * kDegToRad;
  out.angle_increment_rad = distance->angular_step_1e4deg / 1e4 * kDegToRad;
  out.range_min_m = geometry.range_min_m;
  out.range_max_m = geometry.range_max_m;
  out.ranges_m.reserve(distance->values.size());
  for (const std::uint16_t raw : distance->values) {
    // DIST values are in mm after scaling; raw 0 means "no echo" and stays 0 (a no-return).
    const double millimetres =
        raw == 0 ? 0.0 : raw * double{distance->scale_factor} + distance->scale_offset;
    out.ranges_m.push_back(static_cast<float>(millimetres / 1000.0));
  }
  if (const LmdChannel* rssi = scan.channel("RSSI1");
      rssi != nullptr && rssi->values.size() == distance->values.size()) {
    for (const std::uint16_t raw : rssi->values) {
      out.intensities.push_back(
          static_cast<float>(raw * double{rssi->scale_factor} + rssi->scale_offset));
    }
  }
  return out;
}

}  // namespace laserslam

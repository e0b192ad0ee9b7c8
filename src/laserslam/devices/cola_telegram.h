#pragma once

// SICK CoLa framing and field coding (SICK "Telegram Listing, ranging sensors LMS1xx, LMS5xx,
// TiM2xx/5xx/7xx, ...", 8014631, chapter 2 "Communication format"):
//  - CoLa-B (2.1 "Binary telegram"): 02 02 02 02, payload length as 4-byte big-endian, payload,
//    one checksum byte = XOR of the payload bytes. Values are big-endian binary.
//  - CoLa-A (2.2 "ASCII telegram"): STX (02) payload ETX (03), no checksum. Values are text
//    tokens separated by one space: hexadecimal without leading zeros, or decimal with a sign
//    (+/-); reals are the hexadecimal of their IEEE-754 bits.
// In both the payload starts "<type> <name>" (sRN, sWN, sMN, sEN; answers sRA, sWA, sAN, sEA,
// sSN; errors sFA), e.g. "sRN FirmwareVersion".

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

enum class ColaFormat { kBinary, kAscii };

// Frame finders (fuzz entry points): see FrameMatch.
FrameMatch find_cola_b_frame(std::span<const std::uint8_t> bytes);
FrameMatch find_cola_a_frame(std::span<const std::uint8_t> bytes);
FrameFinder cola_frame_finder(ColaFormat format);

std::vector<std::uint8_t> encode_cola_frame(ColaFormat format,
                                            std::span<const std::uint8_t> payload);
// The payload of a whole frame as find_cola_*_frame returned it.
std::span<const std::uint8_t> cola_frame_payload(ColaFormat format,
                                                 std::span<const std::uint8_t> frame);

// Reads the fields of a payload in order. Throws ProtocolError when the payload ends early or a
// token is not a number.
class ColaReader {
 public:
  ColaReader(std::span<const std::uint8_t> payload, ColaFormat format);

  // "<type> <name>" of the telegram: the two words before the data.
  std::string word();
  std::uint8_t u8() { return static_cast<std::uint8_t>(unsigned_value(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(unsigned_value(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_value(4)); }
  std::int32_t i32();
  float f32();
  // A string of fixed length (binary) or one token (ASCII): "DIST1".
  std::string fixed_string(std::size_t length);
  // A string preceded by its length (u16 in binary, a token in ASCII).
  std::string flex_string();
  bool at_end() const;
  std::size_t position() const { return position_; }

 private:
  std::uint64_t unsigned_value(std::size_t bytes);
  std::string_view token();
  std::span<const std::uint8_t> take(std::size_t count);

  std::span<const std::uint8_t> payload_;
  ColaFormat format_;
  std::size_t position_ = 0;
};

// Builds a payload field by field (the emulator's answers and the driver's requests).
class ColaWriter {
 public:
  ColaWriter(ColaFormat format, std::string_view type, std::string_view name);

  ColaWriter& u8(std::uint8_t value) { return unsigned_value(value, 1); }
  ColaWriter& u16(std::uint16_t value) { return unsigned_value(value, 2); }
  ColaWriter& u32(std::uint32_t value) { return unsigned_value(value, 4); }
  ColaWriter& i32(std::int32_t value);
  ColaWriter& f32(float value);
  ColaWriter& fixed_string(std::string_view text);
  ColaWriter& flex_string(std::string_view text);
  // Bytes as they are, binary only (the login's password hash is one u32 in either format).
  const std::vector<std::uint8_t>& payload() const { return payload_; }
  std::vector<std::uint8_t> frame() const { return encode_cola_frame(format_, payload_); }

 private:
  ColaWriter& unsigned_value(std::uint64_t value, std::size_t bytes);
  void separator();

  ColaFormat format_;
  std::vector<std::uint8_t> payload_;
  bool has_fields_ = false;
};

std::string to_string(std::span<const std::uint8_t> bytes);

}  // namespace laserslam

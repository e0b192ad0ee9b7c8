#include "laserslam/devices/lms200_telegram.h"

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::uint8_t kStx = 0x02;
constexpr std::size_t kHeader = 4;           // STX, address, length (2)
constexpr std::size_t kMaxBodyBytes = 1024;  // B0 with 401 values is 806 bytes

}  // namespace

std::uint16_t lms200_crc(std::span<const std::uint8_t> bytes) {
  // The telegram listing's CreateCRC routine: generator polynomial 8005h, initial value 0; each
  // step shifts the CRC left one bit and XORs in the current and the previous byte as a word.
  constexpr std::uint16_t kGeneratorPolynomial = 0x8005;
  std::uint16_t crc = 0;
  std::uint8_t current = 0;
  for (const std::uint8_t byte : bytes) {
    const std::uint8_t previous = current;
    current = byte;
    if (crc & 0x8000) {
      crc = static_cast<std::uint16_t>(((crc & 0x7FFF) << 1) ^ kGeneratorPolynomial);
    } else {
      crc = static_cast<std::uint16_t>(crc << 1);
    }
    crc ^= static_cast<std::uint16_t>(current | (previous << 8));
  }
  return crc;
}

std::vector<std::uint8_t> encode_lms200_telegram(std::uint8_t address,
                                                 std::span<const std::uint8_t> body) {
  std::vector<std::uint8_t> telegram;
  telegram.reserve(kHeader + body.size() + 2);
  telegram.push_back(kStx);
  telegram.push_back(address);
  telegram.push_back(static_cast<std::uint8_t>(body.size()));
  telegram.push_back(static_cast<std::uint8_t>(body.size() >> 8));
  for (const std::uint8_t byte : body) telegram.push_back(byte);
  const std::uint16_t crc = lms200_crc(telegram);
  telegram.push_back(static_cast<std::uint8_t>(crc));
  telegram.push_back(static_cast<std::uint8_t>(crc >> 8));
  return telegram;
}

FrameMatch find_lms200_frame(std::span<const std::uint8_t> bytes) {
  FrameMatch match;
  if (!bytes.empty() && (bytes[0] == kLms200Ack || bytes[0] == kLms200Nak)) {
    match.status = FrameMatch::Status::kFrame;
    match.length = 1;
    return match;
  }
  std::size_t start = 0;
  while (start < bytes.size() && bytes[start] != kStx) ++start;
  match.skipped = start;
  const auto frame = bytes.subspan(start);
  if (frame.size() < kHeader) return match;
  const std::size_t body = frame[2] | (std::size_t{frame[3]} << 8);
  if (body == 0 || body > kMaxBodyBytes) {
    match.status = FrameMatch::Status::kCorrupt;  // an STX inside garbage: look further on
    match.length = 1;
    match.error = "LMS200 length " + std::to_string(body) + " out of range";
    return match;
  }
  if (frame.size() < kHeader + body + 2) return match;
  const std::uint16_t crc = lms200_crc(frame.first(kHeader + body));
  const std::uint16_t sent = frame[kHeader + body] | (frame[kHeader + body + 1] << 8);
  if (crc != sent) {
    match.status = FrameMatch::Status::kCorrupt;
    match.length = 1;  // drop the STX only: the real next telegram may start inside
    match.error = "LMS200 CRC mismatch";
    return match;
  }
  match.status = FrameMatch::Status::kFrame;
  match.length = kHeader + body + 2;
  return match;
}

Lms200Telegram parse_lms200_telegram(std::span<const std::uint8_t> frame, bool is_answer) {
  const std::size_t minimum = kHeader + 2 + (is_answer ? 2 : 1);
  if (frame.size() < minimum || frame[0] != kStx) throw ProtocolError("not an LMS200 telegram");
  const std::size_t body = frame[2] | (std::size_t{frame[3]} << 8);
  if (frame.size() != kHeader + body + 2) throw ProtocolError("LMS200 telegram length mismatch");
  Lms200Telegram telegram;
  telegram.address = frame[1];
  telegram.command = frame[kHeader];
  const auto data = frame.subspan(kHeader + 1, body - 1 - (is_answer ? 1 : 0));
  telegram.data.assign(data.begin(), data.end());
  if (is_answer) telegram.status = frame[kHeader + body - 1];
  return telegram;
}

}  // namespace laserslam

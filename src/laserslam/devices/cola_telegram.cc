#include "laserslam/devices/cola_telegram.h"

#include <algorithm>
#include <bit>
#include <charconv>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::uint8_t kStx = 0x02;
constexpr std::uint8_t kEtx = 0x03;
constexpr std::size_t kBinaryHeader = 8;                // 4 × STX + length
constexpr std::uint32_t kMaxPayloadBytes = 256 * 1024;  // far above any LMDscandata

std::uint8_t xor_checksum(std::span<const std::uint8_t> bytes) {
  std::uint8_t sum = 0;
  for (const std::uint8_t byte : bytes) sum ^= byte;
  return sum;
}

}  // namespace

std::string to_string(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

FrameMatch find_cola_b_frame(std::span<const std::uint8_t> bytes) {
  static constexpr std::uint8_t kMagic[4] = {kStx, kStx, kStx, kStx};
  const auto start = std::search(bytes.begin(), bytes.end(), std::begin(kMagic), std::end(kMagic));
  FrameMatch match;
  match.skipped = static_cast<std::size_t>(start - bytes.begin());
  const auto frame = bytes.subspan(match.skipped);
  if (frame.size() < kBinaryHeader) {
    // Keep a partial magic at the end; anything else before it is garbage.
    std::size_t keep = 0;
    while (keep < frame.size() && frame[keep] == kStx) ++keep;
    match.skipped += frame.size() - keep;
    return match;
  }
  const std::uint32_t length = (std::uint32_t{frame[4]} << 24) | (std::uint32_t{frame[5]} << 16) |
                               (std::uint32_t{frame[6]} << 8) | std::uint32_t{frame[7]};
  if (length == 0 || length > kMaxPayloadBytes) {
    // Not a real header: drop the magic and look again (section 2.1: length = payload bytes).
    match.status = FrameMatch::Status::kCorrupt;
    match.length = 4;
    match.error = "CoLa-B length " + std::to_string(length) + " out of range";
    return match;
  }
  if (frame.size() < kBinaryHeader + length + 1) return match;
  const auto payload = frame.subspan(kBinaryHeader, length);
  if (xor_checksum(payload) != frame[kBinaryHeader + length]) {
    // Drop only the magic: if the length was what broke, the next frame is still in the bytes.
    match.status = FrameMatch::Status::kCorrupt;
    match.length = 4;
    match.error = "CoLa-B checksum mismatch";
    return match;
  }
  match.status = FrameMatch::Status::kFrame;
  match.length = kBinaryHeader + length + 1;
  return match;
}

FrameMatch find_cola_a_frame(std::span<const std::uint8_t> bytes) {
  // A frame holds no STX, so a frame ends at the first ETX and starts at the last STX before it;
  // bytes before that STX are garbage (an interrupted frame or noise).
  FrameMatch match;
  const auto first_stx = std::find(bytes.begin(), bytes.end(), kStx);
  if (first_stx == bytes.end()) {
    match.skipped = bytes.size();
    return match;
  }
  const auto etx = std::find(first_stx, bytes.end(), kEtx);
  auto start = first_stx;
  for (auto it = first_stx; it != etx; ++it) {
    if (*it == kStx) start = it;
  }
  match.skipped = static_cast<std::size_t>(start - bytes.begin());
  if (etx == bytes.end()) return match;
  match.status = FrameMatch::Status::kFrame;
  match.length = static_cast<std::size_t>(etx - start) + 1;
  return match;
}

FrameFinder cola_frame_finder(ColaFormat format) {
  return format == ColaFormat::kBinary ? FrameFinder(find_cola_b_frame)
                                       : FrameFinder(find_cola_a_frame);
}

std::vector<std::uint8_t> encode_cola_frame(ColaFormat format,
                                            std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> frame;
  frame.reserve(payload.size() + kBinaryHeader + 1);
  const auto append = [&frame](std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t byte : bytes) frame.push_back(byte);
  };
  if (format == ColaFormat::kAscii) {
    frame.push_back(kStx);
    append(payload);
    frame.push_back(kEtx);
    return frame;
  }
  const auto length = static_cast<std::uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) frame.push_back(kStx);
  for (int shift = 24; shift >= 0; shift -= 8) {
    frame.push_back(static_cast<std::uint8_t>(length >> shift));
  }
  append(payload);
  frame.push_back(xor_checksum(payload));
  return frame;
}

std::span<const std::uint8_t> cola_frame_payload(ColaFormat format,
                                                 std::span<const std::uint8_t> frame) {
  if (format == ColaFormat::kAscii) {
    if (frame.size() < 2) throw ProtocolError("CoLa-A frame too short");
    return frame.subspan(1, frame.size() - 2);
  }
  if (frame.size() < kBinaryHeader + 1) throw ProtocolError("CoLa-B frame too short");
  return frame.subspan(kBinaryHeader, frame.size() - kBinaryHeader - 1);
}

ColaReader::ColaReader(std::span<const std::uint8_t> payload, ColaFormat format)
    : payload_(payload), format_(format) {}

bool ColaReader::at_end() const {
  std::size_t p = position_;
  if (format_ == ColaFormat::kAscii) {
    while (p < payload_.size() && payload_[p] == ' ') ++p;
  }
  return p >= payload_.size();
}

std::span<const std::uint8_t> ColaReader::take(std::size_t count) {
  if (payload_.size() - position_ < count) {
    throw ProtocolError("telegram ends early at byte " + std::to_string(position_));
  }
  const auto part = payload_.subspan(position_, count);
  position_ += count;
  return part;
}

std::string_view ColaReader::token() {
  while (position_ < payload_.size() && payload_[position_] == ' ') ++position_;
  const std::size_t start = position_;
  while (position_ < payload_.size() && payload_[position_] != ' ') ++position_;
  if (start == position_) {
    throw ProtocolError("telegram ends early at byte " + std::to_string(position_));
  }
  return {reinterpret_cast<const char*>(payload_.data()) + start, position_ - start};
}

std::string ColaReader::word() {
  // Command words are text in both formats and end at one space (2.4 "Command basics").
  const std::size_t start = position_;
  while (position_ < payload_.size() && payload_[position_] != ' ') ++position_;
  std::string text = to_string(payload_.subspan(start, position_ - start));
  if (position_ < payload_.size()) ++position_;  // the space
  if (text.empty()) throw ProtocolError("telegram without command word");
  return text;
}

std::uint64_t ColaReader::unsigned_value(std::size_t bytes) {
  if (format_ == ColaFormat::kBinary) {
    std::uint64_t value = 0;
    for (const std::uint8_t byte : take(bytes)) value = (value << 8) | byte;
    return value;
  }
  const std::string_view text = token();
  std::uint64_t value = 0;
  std::from_chars_result parsed{};
  if (text[0] == '+' || text[0] == '-') {
    std::int64_t signed_value = 0;
    parsed = std::from_chars(text.data() + 1, text.data() + text.size(), signed_value);
    value = static_cast<std::uint64_t>(text[0] == '-' ? -signed_value : signed_value);
  } else {
    parsed = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  }
  if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size()) {
    throw ProtocolError("not a number: '" + std::string(text) + "'");
  }
  const std::uint64_t mask = bytes >= 8 ? ~0ULL : (1ULL << (8 * bytes)) - 1;
  return value & mask;
}

std::int32_t ColaReader::i32() { return static_cast<std::int32_t>(u32()); }

float ColaReader::f32() { return std::bit_cast<float>(u32()); }

std::string ColaReader::fixed_string(std::size_t length) {
  if (format_ == ColaFormat::kAscii) return std::string(token());
  return to_string(take(length));
}

std::string ColaReader::flex_string() {
  const std::uint16_t length = u16();
  if (format_ == ColaFormat::kAscii) {
    if (length == 0) return {};
    if (position_ < payload_.size() && payload_[position_] == ' ') ++position_;
  }
  return to_string(take(length));
}

ColaWriter::ColaWriter(ColaFormat format, std::string_view type, std::string_view name)
    : format_(format) {
  payload_.insert(payload_.end(), type.begin(), type.end());
  payload_.push_back(' ');
  payload_.insert(payload_.end(), name.begin(), name.end());
}

void ColaWriter::separator() {
  // Binary: one space after the name, then the values back to back; ASCII: a space before each.
  if (format_ == ColaFormat::kAscii || !has_fields_) payload_.push_back(' ');
  has_fields_ = true;
}

ColaWriter& ColaWriter::unsigned_value(std::uint64_t value, std::size_t bytes) {
  separator();
  if (format_ == ColaFormat::kBinary) {
    for (std::size_t i = bytes; i-- > 0;)
      payload_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
    return *this;
  }
  char text[24] = {};
  const auto end = std::to_chars(std::begin(text), std::end(text), value, 16).ptr;
  for (const char* c = text; c != end; ++c) {
    payload_.push_back(static_cast<std::uint8_t>(*c >= 'a' ? *c - 'a' + 'A' : *c));
  }
  return *this;
}

ColaWriter& ColaWriter::i32(std::int32_t value) { return u32(static_cast<std::uint32_t>(value)); }

ColaWriter& ColaWriter::f32(float value) { return u32(std::bit_cast<std::uint32_t>(value)); }

ColaWriter& ColaWriter::fixed_string(std::string_view text) {
  separator();
  payload_.insert(payload_.end(), text.begin(), text.end());
  return *this;
}

ColaWriter& ColaWriter::flex_string(std::string_view text) {
  u16(static_cast<std::uint16_t>(text.size()));
  if (format_ == ColaFormat::kAscii && !text.empty()) payload_.push_back(' ');
  payload_.insert(payload_.end(), text.begin(), text.end());
  return *this;
}

}  // namespace laserslam

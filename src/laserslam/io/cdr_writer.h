#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace laserslam {

// Writes a ROS 2 message as little-endian plain CDR (XCDR1, what rmw writes): the encapsulation
// header 00 01 00 00, then each primitive aligned to its size (at most 8) from the header's end,
// strings as uint32 length with the NUL, sequences as uint32 count. The inverse of decode_cdr.
class CdrWriter {
 public:
  CdrWriter() { bytes_.assign("\x00\x01\x00\x00", 4); }

  template <typename T>
  void put(T value) {
    align(sizeof(T));
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the host is little-endian (x86, ARM)
    bytes_.append(raw, sizeof(T));
  }
  void string(std::string_view text) {
    put(static_cast<std::uint32_t>(text.size() + 1));
    bytes_.append(text);
    bytes_.push_back('\0');
  }
  void count(std::size_t elements) { put(static_cast<std::uint32_t>(elements)); }
  void raw(std::string_view bytes) { bytes_.append(bytes); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  void align(std::size_t size) {
    const std::size_t at = bytes_.size() - 4;
    bytes_.append((size - at % size) % size, '\0');
  }

  std::string bytes_;
};

}  // namespace laserslam

#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/ros_msg_schema.h"

namespace laserslam {

// A decoded ROS 2 message: a tree of values shaped by its MsgSchema (structs point at their
// MsgDefinition: keep the schema alive while the value is used). Structs hold their fields in
// schema order; arrays their elements (float32 arrays, a laser scan's ranges, as floats()).
class MsgValue {
 public:
  enum class Kind { kBool, kInt, kUint, kFloat, kString, kArray, kStruct };

  Kind kind() const { return kind_; }
  // Numbers of any kind (bool as 0/1), as the caller needs them.
  double number() const;
  std::int64_t integer() const;
  std::uint64_t unsigned_integer() const;
  bool boolean() const { return number() != 0.0; }
  const std::string& text() const;

  // Struct fields by name; throws CdrError naming the struct and field when it has none.
  const MsgValue& operator[](std::string_view field) const;
  bool has(std::string_view field) const;
  // Array elements.
  std::size_t size() const;
  const MsgValue& at(std::size_t index) const;
  // A numeric array as floats (float32 arrays without conversion).
  std::vector<float> floats() const;
  std::vector<double> doubles() const;

  const MsgDefinition* definition() const { return definition_; }
  const std::vector<MsgValue>& items() const { return items_; }

 private:
  friend class CdrDecoder;

  Kind kind_ = Kind::kStruct;
  bool bool_ = false;
  std::int64_t int_ = 0;
  std::uint64_t uint_ = 0;
  double float_ = 0.0;
  std::string string_;
  std::vector<float> float32s_;  // kArray of float32
  bool is_float32_array_ = false;
  std::vector<MsgValue> items_;                // array elements, or struct fields
  const MsgDefinition* definition_ = nullptr;  // structs
};

// A CDR message that does not match its schema: shorter than the fields, a bad string, ...
class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Decodes a serialised ROS 2 message (OMG CDR as rmw writes it, XCDR1: a 4-byte encapsulation
// header 00 00 (big-endian) or 00 01 (little-endian) + options; each primitive aligned to its
// size, at most 8, from the end of the header; strings as uint32 length with NUL; sequences as
// uint32 count; fixed arrays without count) by the message's schema. Throws CdrError naming the
// type and field where the bytes and the schema disagree.
MsgValue decode_cdr(const MsgSchema& schema, std::string_view bytes);

}  // namespace laserslam

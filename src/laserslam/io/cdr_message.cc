#include "laserslam/io/cdr_message.h"

#include <cstring>

namespace laserslam {

double MsgValue::number() const {
  switch (kind_) {
    case Kind::kBool:
      return bool_ ? 1.0 : 0.0;
    case Kind::kInt:
      return static_cast<double>(int_);
    case Kind::kUint:
      return static_cast<double>(uint_);
    case Kind::kFloat:
      return float_;
    default:
      throw CdrError("value is not a number");
  }
}

std::int64_t MsgValue::integer() const {
  if (kind_ == Kind::kInt) return int_;
  if (kind_ == Kind::kUint) return static_cast<std::int64_t>(uint_);
  return static_cast<std::int64_t>(number());
}

std::uint64_t MsgValue::unsigned_integer() const {
  if (kind_ == Kind::kUint) return uint_;
  if (kind_ == Kind::kInt) return static_cast<std::uint64_t>(int_);
  return static_cast<std::uint64_t>(number());
}

const std::string& MsgValue::text() const {
  if (kind_ != Kind::kString) throw CdrError("value is not a string");
  return string_;
}

bool MsgValue::has(std::string_view field) const {
  if (kind_ != Kind::kStruct || definition_ == nullptr) return false;
  for (const MsgField& f : definition_->fields) {
    if (f.name == field) return true;
  }
  return false;
}

const MsgValue& MsgValue::operator[](std::string_view field) const {
  if (kind_ == Kind::kStruct && definition_ != nullptr) {
    for (std::size_t i = 0; i < definition_->fields.size(); ++i) {
      if (definition_->fields[i].name == field) return items_[i];
    }
    throw CdrError(definition_->name + " has no field " + std::string(field));
  }
  throw CdrError("value is not a message (looking for field " + std::string(field) + ")");
}

std::size_t MsgValue::size() const {
  if (kind_ != Kind::kArray) throw CdrError("value is not an array");
  return is_float32_array_ ? float32s_.size() : items_.size();
}

const MsgValue& MsgValue::at(std::size_t index) const {
  if (kind_ != Kind::kArray || is_float32_array_) throw CdrError("value is not an array of values");
  return items_.at(index);
}

std::vector<float> MsgValue::floats() const {
  if (kind_ != Kind::kArray) throw CdrError("value is not an array");
  if (is_float32_array_) return float32s_;
  std::vector<float> values;
  values.reserve(items_.size());
  for (const MsgValue& item : items_) values.push_back(static_cast<float>(item.number()));
  return values;
}

std::vector<double> MsgValue::doubles() const {
  if (kind_ != Kind::kArray) throw CdrError("value is not an array");
  if (is_float32_array_) return {float32s_.begin(), float32s_.end()};
  std::vector<double> values;
  values.reserve(items_.size());
  for (const MsgValue& item : items_) values.push_back(item.number());
  return values;
}

// Reads the bytes front to back, field by field.
class CdrDecoder {
 public:
  CdrDecoder(std::string_view bytes, const std::string& type) : type_(type) {
    if (bytes.size() < 4) fail("the message is shorter than its 4-byte CDR header");
    const auto kind = static_cast<unsigned char>(bytes[1]);
    if (bytes[0] != 0 || kind > 1) {
      fail("CDR encapsulation " + std::to_string(static_cast<unsigned char>(bytes[0])) + "/" +
           std::to_string(kind) + " is not plain CDR (00 00 big-endian or 00 01 little-endian)");
    }
    little_endian_ = kind == 1;
    body_ = bytes.substr(4);
  }

  MsgValue message(const MsgDefinition& definition) {
    MsgValue value;
    value.kind_ = MsgValue::Kind::kStruct;
    value.definition_ = &definition;
    // An empty message is one uint8 in CDR (rosidl's structure_needs_at_least_one_member).
    if (definition.fields.empty()) skip(1, 1);
    value.items_.reserve(definition.fields.size());
    for (const MsgField& field : definition.fields) {
      path_.push_back({&field.name, kNoIndex});
      value.items_.push_back(this->field(field));
      path_.pop_back();
    }
    return value;
  }

  void finish() const {
    // Writers pad a message to a multiple of 4 bytes: up to 3 bytes may follow the last field.
    if (body_.size() - at_ > 3) {
      throw CdrError(type_ + ": " + std::to_string(body_.size() - at_) +
                     " bytes left after the last field (the schema does not describe them)");
    }
  }

 private:
  MsgValue field(const MsgField& field) {
    if (field.array == MsgArray::kNone) return element(field);
    std::size_t count = field.array_size;
    if (field.array != MsgArray::kFixed) {
      count = integer<std::uint32_t>();
      if (field.array == MsgArray::kBounded && count > field.array_size) {
        fail("holds " + std::to_string(count) + " elements, its bound is " +
             std::to_string(field.array_size));
      }
    }
    // Every element takes at least one byte: a count beyond the bytes left is corrupt (and must
    // not reserve memory for it).
    if (count > body_.size() - at_) {
      fail("declares " + std::to_string(count) + " elements, more than the " +
           std::to_string(body_.size() - at_) + " bytes left");
    }
    MsgValue array;
    array.kind_ = MsgValue::Kind::kArray;
    if (field.type == MsgPrimitive::kFloat32) {
      array.is_float32_array_ = true;
      align(4);
      need(count * 4);
      array.float32s_.resize(count);
      for (float& value : array.float32s_) value = load<float>();
      return array;
    }
    array.items_.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      path_.back().second = i;
      array.items_.push_back(element(field));
    }
    path_.back().second = kNoIndex;
    return array;
  }

  MsgValue element(const MsgField& field) {
    MsgValue value;
    switch (field.type) {
      case MsgPrimitive::kBool:
        value.kind_ = MsgValue::Kind::kBool;
        value.bool_ = integer<std::uint8_t>() != 0;
        break;
      case MsgPrimitive::kByte:
      case MsgPrimitive::kChar:
      case MsgPrimitive::kUint8:
        return unsigned_value(integer<std::uint8_t>());
      case MsgPrimitive::kUint16:
        return unsigned_value(integer<std::uint16_t>());
      case MsgPrimitive::kUint32:
        return unsigned_value(integer<std::uint32_t>());
      case MsgPrimitive::kUint64:
        return unsigned_value(integer<std::uint64_t>());
      case MsgPrimitive::kInt8:
        return signed_value(static_cast<std::int8_t>(integer<std::uint8_t>()));
      case MsgPrimitive::kInt16:
        return signed_value(static_cast<std::int16_t>(integer<std::uint16_t>()));
      case MsgPrimitive::kInt32:
        return signed_value(static_cast<std::int32_t>(integer<std::uint32_t>()));
      case MsgPrimitive::kInt64:
        return signed_value(static_cast<std::int64_t>(integer<std::uint64_t>()));
      case MsgPrimitive::kFloat32:
        value.kind_ = MsgValue::Kind::kFloat;
        align(4);
        need(4);
        value.float_ = load<float>();
        break;
      case MsgPrimitive::kFloat64:
        value.kind_ = MsgValue::Kind::kFloat;
        align(8);
        need(8);
        value.float_ = load<double>();
        break;
      case MsgPrimitive::kString:
        value.kind_ = MsgValue::Kind::kString;
        value.string_ = string();
        break;
      case MsgPrimitive::kWString:
        fail("wstring fields are not supported");
      case MsgPrimitive::kMessage:
        return message(*field.message);
    }
    return value;
  }

  static MsgValue unsigned_value(std::uint64_t number) {
    MsgValue value;
    value.kind_ = MsgValue::Kind::kUint;
    value.uint_ = number;
    return value;
  }
  static MsgValue signed_value(std::int64_t number) {
    MsgValue value;
    value.kind_ = MsgValue::Kind::kInt;
    value.int_ = number;
    return value;
  }

  std::string string() {
    const auto length = integer<std::uint32_t>();
    need(length);
    std::string_view text = body_.substr(at_, length);
    at_ += length;
    if (length > 0) {
      if (text.back() != '\0') fail("string does not end with its NUL byte");
      text.remove_suffix(1);
    }
    return std::string(text);
  }

  template <typename T>
  T integer() {
    align(sizeof(T));
    need(sizeof(T));
    return load<T>();
  }

  template <typename T>
  T load() {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, body_.data() + at_, sizeof(T));
    if (!little_endian_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    at_ += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));  // the host is little-endian (x86, ARM)
    return value;
  }

  void align(std::size_t size) {
    const std::size_t padding = (size - at_ % size) % size;
    at_ = std::min(body_.size(), at_ + padding);
  }
  void skip(std::size_t size, std::size_t alignment) {
    align(alignment);
    need(size);
    at_ += size;
  }
  void need(std::size_t count) const {
    if (count > body_.size() - at_) {
      fail("the message ends here (needs " + std::to_string(count) + " bytes at byte " +
           std::to_string(at_ + 4) + " of " + std::to_string(body_.size() + 4) + ")");
    }
  }
  // The field being read, as "header.stamp" or "transforms[2].child_frame_id", built only
  // for an error.
  std::string path() const {
    std::string text;
    for (const auto& [name, index] : path_) {
      text += (text.empty() ? "" : ".") + *name;
      if (index != kNoIndex) text += "[" + std::to_string(index) + "]";
    }
    return text;
  }
  [[noreturn]] void fail(const std::string& message) const {
    const std::string field = path();
    throw CdrError(type_ + (field.empty() ? "" : " field " + field) + ": " + message);
  }

  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

  const std::string& type_;
  std::string_view body_;
  bool little_endian_ = true;
  std::size_t at_ = 0;
  std::vector<std::pair<const std::string*, std::size_t>> path_;
};

MsgValue decode_cdr(const MsgSchema& schema, std::string_view bytes) {
  CdrDecoder decoder(bytes, schema.type_name());
  MsgValue value = decoder.message(schema.root());
  decoder.finish();
  return value;
}

}  // namespace laserslam

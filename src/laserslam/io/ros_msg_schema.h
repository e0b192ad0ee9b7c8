#pragma once

#include <cstddef>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// A ROS 2 message definition as a bag carries it: the "ros2msg" schema encoding of MCAP
// (https://mcap.dev/spec/registry, "ros2msg"), which is also the text of rosbag2's
// message_definitions table: the .msg text of the type, then each type it uses after a line of
// '=' and "MSG: package/Type". Fields are "type name [default]"; constants ("type NAME=value")
// and comments are skipped. Types: bool, byte, char, float32/64, (u)int8/16/32/64, string,
// string<=N, nested messages (package/Type, package/msg/Type, or Type of the same package), each
// as is, T[N], T[] or T[<=N].
enum class MsgPrimitive {
  kBool,
  kByte,
  kChar,
  kFloat32,
  kFloat64,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kString,
  kWString,
  kMessage,
};

enum class MsgArray { kNone, kFixed, kBounded, kUnbounded };

struct MsgDefinition;

struct MsgField {
  std::string name;
  MsgPrimitive type = MsgPrimitive::kInt32;
  const MsgDefinition* message = nullptr;  // for kMessage
  std::string type_name;                   // as written, for messages
  MsgArray array = MsgArray::kNone;
  std::size_t array_size = 0;  // kFixed: the length; kBounded: the bound
};

struct MsgDefinition {
  std::string name;  // package/Type (without "/msg/")
  std::vector<MsgField> fields;
};

class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The parsed definitions of one type and those it uses. Throws SchemaError naming the type,
// line and what does not parse, or the nested type the text does not define.
class MsgSchema {
 public:
  MsgSchema(std::string_view type_name, std::string_view text);
  MsgSchema(const MsgSchema&) = delete;
  MsgSchema& operator=(const MsgSchema&) = delete;

  const MsgDefinition& root() const { return *definitions_.front(); }
  const std::string& type_name() const { return root().name; }

 private:
  void resolve();
  void check_acyclic(const MsgDefinition& definition, std::set<const MsgDefinition*>& done,
                     std::vector<const MsgDefinition*>& path) const;

  std::vector<std::unique_ptr<MsgDefinition>> definitions_;
};

// "sensor_msgs/msg/LaserScan" and "sensor_msgs/LaserScan" → "sensor_msgs/LaserScan".
std::string normalized_type_name(std::string_view type_name);

}  // namespace laserslam

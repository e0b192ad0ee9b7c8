#include "laserslam/io/ros_msg_schema.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <set>

namespace laserslam {
namespace {

const std::map<std::string_view, MsgPrimitive>& primitives() {
  static const std::map<std::string_view, MsgPrimitive> kPrimitives = {
      {"bool", MsgPrimitive::kBool},       {"byte", MsgPrimitive::kByte},
      {"char", MsgPrimitive::kChar},       {"float32", MsgPrimitive::kFloat32},
      {"float64", MsgPrimitive::kFloat64}, {"int8", MsgPrimitive::kInt8},
      {"uint8", MsgPrimitive::kUint8},     {"int16", MsgPrimitive::kInt16},
      {"uint16", MsgPrimitive::kUint16},   {"int32", MsgPrimitive::kInt32},
      {"uint32", MsgPrimitive::kUint32},   {"int64", MsgPrimitive::kInt64},
      {"uint64", MsgPrimitive::kUint64},   {"string", MsgPrimitive::kString},
      {"wstring", MsgPrimitive::kWString},
  };
  return kPrimitives;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())) != 0)
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0)
    text.remove_suffix(1);
  return text;
}

// The line without its comment ('#' outside quotes).
std::string_view without_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

bool parse_size(std::string_view text, std::size_t& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

class DefinitionParser {
 public:
  DefinitionParser(MsgDefinition& definition, std::size_t first_line)
      : definition_(definition), line_number_(first_line) {}

  void line(std::string_view raw) {
    ++line_number_;
    const std::string_view text = trim(without_comment(raw));
    if (text.empty()) return;
    const auto space = text.find_first_of(" \t");
    if (space == std::string_view::npos) fail("'" + std::string(text) + "' has no field name");
    const std::string_view type = text.substr(0, space);
    const std::string_view rest = trim(text.substr(space));
    const auto name_end = rest.find_first_of(" \t=");
    const std::string_view name = rest.substr(0, name_end);
    // A constant: "type NAME=value" (no array, not read from the message).
    if (name_end != std::string_view::npos) {
      const std::string_view after = trim(rest.substr(name_end));
      if (!after.empty() && after.front() == '=') return;
    }
    if (name.empty()) fail("field of type " + std::string(type) + " has no name");
    MsgField field;
    field.name = std::string(name);
    parse_type(type, field);
    definition_.fields.push_back(std::move(field));
  }

 private:
  void parse_type(std::string_view type, MsgField& field) const {
    const auto bracket = type.find('[');
    if (bracket != std::string_view::npos) {
      if (type.back() != ']') fail("array type " + std::string(type) + " has no closing ']'");
      const std::string_view size = type.substr(bracket + 1, type.size() - bracket - 2);
      if (size.empty()) {
        field.array = MsgArray::kUnbounded;
      } else if (size.substr(0, 2) == "<=") {
        field.array = MsgArray::kBounded;
        if (!parse_size(size.substr(2), field.array_size))
          fail("bad array bound in " + std::string(type));
      } else {
        field.array = MsgArray::kFixed;
        if (!parse_size(size, field.array_size)) fail("bad array size in " + std::string(type));
      }
      type = type.substr(0, bracket);
    }
    // Bounded strings ("string<=10") read as strings.
    const std::string_view base = type.substr(0, type.find("<="));
    const auto primitive = primitives().find(base);
    if (primitive != primitives().end()) {
      field.type = primitive->second;
      return;
    }
    field.type = MsgPrimitive::kMessage;
    field.type_name = std::string(type);
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw SchemaError(definition_.name + " (schema line " + std::to_string(line_number_) +
                      "): " + message);
  }

  MsgDefinition& definition_;
  std::size_t line_number_;
};

bool is_separator(std::string_view line) {
  line = trim(line);
  return line.size() >= 3 && std::all_of(line.begin(), line.end(), [](char c) { return c == '='; });
}

std::string package_of(const std::string& type) { return type.substr(0, type.find('/')); }

}  // namespace

std::string normalized_type_name(std::string_view type_name) {
  std::string name(trim(type_name));
  const auto msg = name.find("/msg/");
  if (msg != std::string::npos) name.erase(msg, 4);
  return name;
}

MsgSchema::MsgSchema(std::string_view type_name, std::string_view text) {
  definitions_.push_back(std::make_unique<MsgDefinition>());
  definitions_.back()->name = normalized_type_name(type_name);
  std::optional<DefinitionParser> parser(std::in_place, *definitions_.back(), 0);
  std::size_t line_number = 0;
  bool expect_name = false;
  while (!text.empty()) {
    const auto end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++line_number;
    if (is_separator(line)) {
      expect_name = true;
      continue;
    }
    if (expect_name) {
      const std::string_view header = trim(line);
      if (header.substr(0, 4) != "MSG:") {
        throw SchemaError(root().name + " (schema line " + std::to_string(line_number) +
                          "): expected 'MSG: package/Type' after the separator line");
      }
      definitions_.push_back(std::make_unique<MsgDefinition>());
      definitions_.back()->name = normalized_type_name(header.substr(4));
      parser.emplace(*definitions_.back(), line_number);
      expect_name = false;
      continue;
    }
    parser->line(line);
  }
  resolve();
}

void MsgSchema::resolve() {
  std::map<std::string, const MsgDefinition*> by_name;
  for (const auto& definition : definitions_) by_name.emplace(definition->name, definition.get());
  for (const auto& definition : definitions_) {
    for (MsgField& field : definition->fields) {
      if (field.type != MsgPrimitive::kMessage) continue;
      std::string name = normalized_type_name(field.type_name);
      if (name.find('/') == std::string::npos) name = package_of(definition->name) + "/" + name;
      const auto found = by_name.find(name);
      if (found == by_name.end()) {
        throw SchemaError(definition->name + ": field " + field.name + " has type " +
                          field.type_name + ", which the schema does not define");
      }
      field.message = found->second;
    }
  }
  std::set<const MsgDefinition*> done;
  std::vector<const MsgDefinition*> path;
  check_acyclic(root(), done, path);
}

// ROS messages cannot contain themselves; a schema that says so would recurse without end.
void MsgSchema::check_acyclic(const MsgDefinition& definition, std::set<const MsgDefinition*>& done,
                              std::vector<const MsgDefinition*>& path) const {
  if (done.count(&definition) != 0) return;
  if (std::find(path.begin(), path.end(), &definition) != path.end()) {
    throw SchemaError(root().name + ": type " + definition.name + " contains itself");
  }
  path.push_back(&definition);
  for (const MsgField& field : definition.fields) {
    if (field.message != nullptr) check_acyclic(*field.message, done, path);
  }
  path.pop_back();
  done.insert(&definition);
}

}  // namespace laserslam

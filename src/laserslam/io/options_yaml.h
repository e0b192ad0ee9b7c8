#pragma once

// Loading options structs from YAML and from `--set key=value` overrides.
//
// An options struct lists its fields once, in a visit() member:
//
//   struct GridOptions {
//     double resolution_m = 0.05;
//     template <typename Visitor> void visit(Visitor& v) { v("resolution_m", resolution_m); }
//     void validate() const;
//   };
//
// Fields may be numbers, bool, std::string, std::vector of numbers, enums that have an ADL
// `enum_names(E)` returning pairs of {value, name}, or nested structs with their own visit().
// Unknown keys and malformed values are errors naming the file, line and dotted key.

#include <yaml-cpp/yaml.h>

#include <concepts>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "laserslam/common/error.h"
#include "laserslam/io/option_suggestion.h"
#include "laserslam/io/yaml_file.h"

namespace laserslam {
namespace options_detail {

struct NameCollector {
  std::set<std::string, std::less<>> names;
  template <typename Field>
  void operator()(std::string_view name, Field& /*field*/) {
    names.emplace(name);
  }
};

template <typename T>
concept Visitable = requires(T& t, NameCollector& v) {
  t.visit(v);
};

template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_names(e);
};

template <typename T>
struct IsNumberVector : std::false_type {};
template <typename T>
struct IsNumberVector<std::vector<T>> : std::bool_constant<std::is_arithmetic_v<T>> {};

inline std::size_t line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? static_cast<std::size_t>(node.Mark().line + 1) : 0;
}

// Every dotted key of an options struct (nested structs' fields as parent.child), in visit order.
template <typename Options>
void collect_keys(Options& options, const std::string& prefix, std::vector<std::string>& keys) {
  auto collector = [&](std::string_view name, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    const std::string key = prefix.empty() ? std::string(name) : prefix + "." + std::string(name);
    if constexpr (Visitable<Field>) {
      collect_keys(field, key, keys);
    } else {
      keys.push_back(key);
    }
  };
  options.visit(collector);
}

template <typename Options>
std::vector<std::string> all_keys(Options options) {
  std::vector<std::string> keys;
  collect_keys(options, "", keys);
  return keys;
}

// Where a value comes from, for error messages: a file (line known) or the command line.
struct Origin {
  std::string file;                     // empty: the command line
  std::vector<std::string> known_keys;  // every key of the root struct, for "did you mean"
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    if (file.empty()) throw ConfigError(key, message);
    throw InputError(file, line_of(node), key, message);
  }
};

template <typename E>
std::string enum_choices() {
  std::string text;
  for (const auto& [value, name] : enum_names(E{})) {
    if (!text.empty()) text += ", ";
    text += std::string(name);
  }
  return text;
}

template <typename Field>
void read_field(const YAML::Node& node, Field& field, const std::string& key, const Origin& origin);

template <typename Options>
void read_struct(const YAML::Node& node, Options& options, const std::string& prefix,
                 const Origin& origin) {
  if (!node.IsMap()) origin.fail(node, prefix.empty() ? "(root)" : prefix, "expected a map");
  NameCollector collector;
  options.visit(collector);
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      origin.fail(entry.first, prefix.empty() ? "(root)" : prefix, "an option name must be a word");
    }
    const auto name = entry.first.Scalar();
    if (collector.names.count(name) == 0) {
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      origin.fail(entry.first, key, unknown_option_message(key, origin.known_keys));
    }
  }
  auto reader = [&](std::string_view name, auto& field) {
    const YAML::Node child = node[std::string(name)];
    if (child)
      read_field(child, field,
                 prefix.empty() ? std::string(name) : prefix + "." + std::string(name), origin);
  };
  options.visit(reader);
}

template <typename Field>
void read_field(const YAML::Node& node, Field& field, const std::string& key,
                const Origin& origin) {
  if constexpr (Visitable<Field>) {
    read_struct(node, field, key, origin);
  } else if constexpr (NamedEnum<Field>) {
    const auto text = node.IsScalar() ? node.Scalar() : std::string();
    for (const auto& [value, name] : enum_names(Field{})) {
      if (text == name) {
        field = value;
        return;
      }
    }
    origin.fail(node, key, "'" + text + "' is not one of: " + enum_choices<Field>());
  } else if constexpr (std::is_same_v<Field, bool>) {
    try {
      field = node.as<bool>();
    } catch (const YAML::Exception&) {
      origin.fail(node, key, "expected true or false, got '" + node.Scalar() + "'");
    }
  } else if constexpr (std::is_arithmetic_v<Field>) {
    if (!node.IsScalar()) origin.fail(node, key, "expected a number");
    try {
      if constexpr (std::is_floating_point_v<Field>) {
        field = static_cast<Field>(node.as<double>());
      } else {
        const auto value = node.as<long long>();
        if (std::is_unsigned_v<Field> && value < 0) {
          origin.fail(node, key, "must be >= 0, got " + node.Scalar());
        }
        field = static_cast<Field>(value);
      }
    } catch (const YAML::Exception&) {
      origin.fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
  } else if constexpr (std::is_same_v<Field, std::string>) {
    if (!node.IsScalar()) origin.fail(node, key, "expected a string");
    field = node.Scalar();
  } else if constexpr (IsNumberVector<Field>::value) {
    if (!node.IsSequence()) origin.fail(node, key, "expected a list of numbers");
    Field values;
    for (const auto& item : node) {
      typename Field::value_type value{};
      read_field(item, value, key, origin);
      values.push_back(value);
    }
    field = std::move(values);
  } else {
    static_assert(sizeof(Field) == 0, "unsupported option field type");
  }
}

template <typename Field>
YAML::Node write_field(Field& field) {
  if constexpr (Visitable<Field>) {
    YAML::Node node(YAML::NodeType::Map);
    auto writer = [&](std::string_view name, auto& child) {
      node[std::string(name)] = write_field(child);
    };
    field.visit(writer);
    return node;
  } else if constexpr (NamedEnum<Field>) {
    for (const auto& [value, name] : enum_names(Field{})) {
      if (value == field) return YAML::Node(std::string(name));
    }
    return YAML::Node("?");
  } else {
    return YAML::Node(field);
  }
}

// Finds the field at `path` (dotted) and reads `node` into it; returns false if no such field.
template <typename Options>
bool set_path(Options& options, std::string_view path, const YAML::Node& node,
              const std::string& full_key) {
  const auto dot = path.find('.');
  const std::string_view head = path.substr(0, dot);
  bool found = false;
  auto setter = [&](std::string_view name, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if (found || name != head) return;
    if (dot == std::string_view::npos) {
      found = true;
      read_field(node, field, full_key, Origin{});
    } else if constexpr (Visitable<Field>) {
      found = set_path(field, path.substr(dot + 1), node, full_key);
    }
  };
  options.visit(setter);
  return found;
}

}  // namespace options_detail

// Reads the fields present in `node` (a map) into `options`; `file` names the source in errors.
template <typename Options>
void apply_options_yaml(const YAML::Node& node, Options& options, const std::string& file) {
  options_detail::read_struct(node, options, "",
                              options_detail::Origin{file, options_detail::all_keys(options)});
}

// Loads a YAML file into `options` (fields absent from the file keep their values). When
// `section` is not empty only that top-level key of the file is read (absent: nothing changes).
template <typename Options>
void load_options_file(const std::filesystem::path& path, Options& options,
                       const std::string& section = "") {
  YAML::Node root = load_yaml_file(path);
  if (root.IsNull()) return;
  if (!section.empty()) {
    root = root[section];
    if (!root) return;
  }
  apply_options_yaml(root, options, path.string());
}

// Applies one `key=value` override (dotted key, YAML scalar value). Throws ConfigError.
template <typename Options>
void set_option(Options& options, std::string_view assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw ConfigError(std::string(assignment), "expected key=value");
  }
  const std::string key(assignment.substr(0, equals));
  const std::string value(assignment.substr(equals + 1));
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception&) {
    throw ConfigError(key, "cannot parse value '" + value + "'");
  }
  if (!options_detail::set_path(options, key, node, key)) {
    throw ConfigError(key, unknown_option_message(key, options_detail::all_keys(options)));
  }
}

// The options as a YAML document (every field, current values).
template <typename Options>
std::string options_to_yaml(Options options) {
  YAML::Emitter out;
  out << options_detail::write_field(options);
  return std::string(out.c_str()) + "\n";
}

}  // namespace laserslam

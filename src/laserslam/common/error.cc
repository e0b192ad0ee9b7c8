#include "laserslam/common/error.h"

#include <utility>

namespace laserslam {
namespace {

// The CLI prints an error as one line; input bytes quoted in a message (a YAML scalar, a bag's
// version string) may hold line breaks or other control characters, shown escaped.
std::string one_line(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      escaped += "\\n";
    } else if (c == '\r') {
      escaped += "\\r";
    } else if (byte < 0x20 && c != '\t') {
      static constexpr char kHex[] = "0123456789abcdef";
      escaped += {'\\', 'x', kHex[byte >> 4U], kHex[byte & 0xFU]};
    } else {
      escaped += c;
    }
  }
  return escaped;
}

std::string input_error_text(const std::string& file, std::size_t line, const std::string& field,
                             const std::string& message) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
  std::string text;
  text.reserve(file.size() + field.size() + message.size() + 32);
  text.append(file);
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ");
  if (!field.empty()) text.append(field).append(": ");
  text.append(message);
  return one_line(std::move(text));
}

}  // namespace

InputError::InputError(std::string file, std::size_t line, std::string field,
                       const std::string& message)
    : std::runtime_error(input_error_text(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

ConfigError::ConfigError(std::string key, const std::string& message)
    : std::runtime_error(one_line("option " + key + ": " + message)), key_(std::move(key)) {}

OutputError::OutputError(const std::string& path, const std::string& message)
    : std::runtime_error(path + ": " + message) {}

}  // namespace laserslam

#include "laserslam/io/text_fields.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

TextFields::TextFields(std::string_view line, std::string_view file, std::size_t line_number,
                       std::string_view record)
    : file_(file), line_number_(line_number), record_(record) {
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) fields_.push_back(line.substr(start, i - start));
  }
}

void TextFields::fail(std::string_view message) const {
  const std::string_view record = record_.empty() ? type() : record_;
  throw InputError(std::string(file_), line_number_, std::string(record), std::string(message));
}

void TextFields::require_index(std::size_t index, std::string_view field_name) const {
  if (index >= fields_.size()) {
    fail("line ends before field " + std::string(field_name));
  }
}

double TextFields::number(std::size_t index, std::string_view field_name) const {
  require_index(index, field_name);
  const std::string_view text = fields_[index];
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    fail(std::string(field_name) + ": '" + std::string(text) + "' is not a number");
  }
  if (!std::isfinite(value)) {
    fail(std::string(field_name) + ": '" + std::string(text) + "' is not finite");
  }
  return value;
}

float TextFields::range(std::size_t index, std::string_view field_name) const {
  const float value = single(index, field_name);
  if (value < 0.0F) {
    fail(std::string(field_name) + ": negative range " + std::string(fields_[index]));
  }
  return value;
}

float TextFields::single(std::size_t index, std::string_view field_name) const {
  const double value = number(index, field_name);
  // Converting a double beyond float's range is undefined behaviour, not infinity.
  if (std::abs(value) > std::numeric_limits<float>::max()) {
    fail(std::string(field_name) + ": '" + std::string(fields_[index]) + "' is out of range");
  }
  return static_cast<float>(value);
}

long TextFields::integer(std::size_t index, std::string_view field_name) const {
  require_index(index, field_name);
  const std::string_view text = fields_[index];
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    fail(std::string(field_name) + ": '" + std::string(text) + "' is not an integer");
  }
  return value;
}

std::string_view TextFields::text(std::size_t index, std::string_view field_name) const {
  require_index(index, field_name);
  return fields_[index];
}

void TextFields::require_at_least(std::size_t count, std::string_view what) const {
  if (fields_.size() < count) {
    fail("truncated line: expected at least " + std::to_string(count) + " fields (" +
         std::string(what) + "), got " + std::to_string(fields_.size()));
  }
}

void TextFields::require_exactly(std::size_t count, std::string_view what) const {
  if (fields_.size() != count) {
    fail("expected " + std::to_string(count) + " fields (" + std::string(what) + "), got " +
         std::to_string(fields_.size()));
  }
}

}  // namespace laserslam

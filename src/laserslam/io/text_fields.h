#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// Whitespace-separated fields of one line of a text log, with typed accessors that throw an
// InputError naming file, line, message type and field when a field is missing or malformed.
class TextFields {
 public:
  // `record` names the line's kind in errors (TUM, relation); empty: the first field (FLASER).
  TextFields(std::string_view line, std::string_view file, std::size_t line_number,
             std::string_view record = {});

  std::size_t size() const { return fields_.size(); }
  std::string_view operator[](std::size_t index) const { return fields_[index]; }
  std::string_view type() const { return fields_.empty() ? std::string_view() : fields_[0]; }

  double number(std::size_t index, std::string_view field_name) const;
  float range(std::size_t index, std::string_view field_name) const;   // finite and >= 0
  float single(std::size_t index, std::string_view field_name) const;  // fits a float
  long integer(std::size_t index, std::string_view field_name) const;
  std::string_view text(std::size_t index, std::string_view field_name) const;

  // Throws unless at least `count` fields exist.
  void require_at_least(std::size_t count, std::string_view what) const;
  void require_exactly(std::size_t count, std::string_view what) const;

  [[noreturn]] void fail(std::string_view message) const;

 private:
  void require_index(std::size_t index, std::string_view field_name) const;

  std::vector<std::string_view> fields_;
  std::string_view file_;
  std::size_t line_number_;
  std::string_view record_;
};

}  // namespace laserslam

#include "laserslam/io/option_suggestion.h"

#include <algorithm>
#include <cstddef>
#include <set>

namespace laserslam {
namespace {

std::string_view parent_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
}

std::string_view name_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::set<std::string_view> words_of(std::string_view name) {
  std::set<std::string_view> words;
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t end = std::min(name.find('_', begin), name.size());
    if (end > begin) words.insert(name.substr(begin, end - begin));
    begin = end + 1;
  }
  return words;
}

bool words_nest(std::string_view a, std::string_view b) {
  const std::set<std::string_view> wa = words_of(a);
  const std::set<std::string_view> wb = words_of(b);
  if (wa.empty() || wb.empty()) return false;
  return std::includes(wa.begin(), wa.end(), wb.begin(), wb.end()) ||
         std::includes(wb.begin(), wb.end(), wa.begin(), wa.end());
}

// Levenshtein distance (two rows).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::optional<std::string> closest_option_key(std::string_view unknown,
                                              const std::vector<std::string>& known) {
  const std::string_view name = name_of(unknown);
  for (const std::string& key : known) {
    if (name_of(key) == name) return key;
  }
  for (const std::string& key : known) {
    if (parent_of(key) == parent_of(unknown) && words_nest(name_of(key), name)) return key;
  }
  for (const std::string& key : known) {
    if (edit_distance(key, unknown) <= 2) return key;
  }
  return std::nullopt;
}

std::string unknown_option_message(std::string_view unknown,
                                   const std::vector<std::string>& known) {
  const std::optional<std::string> closest = closest_option_key(unknown, known);
  return closest ? "unknown option (did you mean '" + *closest + "'?)" : "unknown option";
}

}  // namespace laserslam

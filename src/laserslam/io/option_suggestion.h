#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// The known option a user most likely meant by `unknown` (a dotted key no options struct has),
// among `known` (every dotted key of the struct): nullopt when none is close. In order:
// - the same name anywhere else in the tree (a key moved under another struct, as
//   job.matcher.min_matched_fraction → job.matcher.point_to_line.min_matched_fraction);
// - under the same parent, a name whose words (split at '_') are a part of the unknown one's or
//   the other way round (a key renamed shorter or longer, as min_matched_points → min_points);
// - a key at most two edits away (a typo).
// Ties go to the key earlier in `known`.
std::optional<std::string> closest_option_key(std::string_view unknown,
                                              const std::vector<std::string>& known);

// "unknown option", with " (did you mean 'KEY'?)" when closest_option_key finds one.
std::string unknown_option_message(std::string_view unknown, const std::vector<std::string>& known);

}  // namespace laserslam

// Spelling suggestions for "did you mean ...?" in configuration errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace felis::config {

/// Optimal-string-alignment edit distance (insertions, deletions, substitutions and swaps of two
/// neighbouring letters each cost 1), compared case-insensitively: "duratoin" -> "duration" is 1.
int edit_distance(const std::string& from, const std::string& to);

/// The candidate closest to `typed`, if it is close enough to be a plausible typo: distance at most
/// max(1, min(3, (length + 2) / 3)) and smaller than the longer of the two lengths. Ties go to the
/// first candidate in the list.
std::optional<std::string> closest_name(const std::string& typed,
                                        const std::vector<std::string>& candidates);

}  // namespace felis::config

// Spelling help for unknown names: "did you mean fcl?".
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace narrowgap::detail {

// Levenshtein distance (insertions, deletions, substitutions), case-insensitive.
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `name`, if one is close enough to be a likely typo
// (at most max(2, |name| / 2) edits); ties go to the earlier candidate.
std::optional<std::string> nearestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace narrowgap::detail

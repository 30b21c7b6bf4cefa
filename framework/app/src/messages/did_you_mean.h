// Suggestions for misspelt keys, values and plugin names ("did you mean
// theta_step?"): the one spelling helper of every message.
#pragma once

#include <string>
#include <vector>

namespace narrowgap::detail {

// Levenshtein distance (insertions, deletions, substitutions), case-sensitive.
int editDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` when it is close enough to be a likely
// typo (at most a third of the word's length, at least 2 edits, or a
// difference in case only); empty otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// "; did you mean X?" or "; expected one of: a, b, c", to end a message.
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);

// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace narrowgap::detail

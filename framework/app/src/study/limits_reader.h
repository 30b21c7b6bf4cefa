// The study's `limits:` section (narrowgap/study/limits.h): each key raises
// (or lowers) one limit, within the ceiling past which the arithmetic breaks.
#pragma once

#include <string>

#include "narrowgap/study/limits.h"
#include "source_node.h"

namespace narrowgap::study_detail {

// The keys of the section, in the order of docs/STUDY_FORMAT.md.
const std::vector<std::string>& limitKeys();

// Reads `node` (a map, or null for none) over `limits`; throws InputError
// naming the key for an unknown key or a value out of its range.
void readLimits(const SourceNode& node, InputLimits* limits);

// The same values as the keys of the section, in its units (MiB, mm): for the
// effective study, key -> text.
std::vector<std::pair<std::string, std::string>> limitValues(const InputLimits& limits);

}  // namespace narrowgap::study_detail

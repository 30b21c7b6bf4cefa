// --set KEY=VALUE overrides: a dotted key path into the study's tree and a
// value read as YAML, spliced in before validation so that the value is
// checked like one written in the file, its messages naming "--set KEY".
#pragma once

#include <string>
#include <vector>

#include "source_node.h"

namespace narrowgap::study_detail {

struct Override {
  std::string key;                // as written: "stack.planner.options.time_limit"
  std::vector<std::string> path;  // its parts
  SourceNode value;               // origin "--set KEY"
};

// Splits "KEY=VALUE" at the first '=' and reads VALUE as YAML. Throws
// InputError naming "--set" for a missing '=', an empty key part or a
// YAML syntax error in the value.
Override parseOverride(const std::string& argument);

// Sets the value at the key path, creating the maps on the way when missing.
// A list item is addressed by its index (scene.obstacles.0.radius); the index
// one past the end appends. A bare stack entry (`collision: fcl`) becomes
// {plugin: fcl} when a key inside it is set. Setting a key inside a scalar
// throws InputError naming "--set KEY".
void applyOverride(SourceNode& root, const Override& override_value);

}  // namespace narrowgap::study_detail

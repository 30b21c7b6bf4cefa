// A checker of the glTF 2.0 rules that matter for result.glb, independent of
// the writer: the GLB container, buffer views within the buffer, accessors
// within their views, POSITION bounds present and true, the node tree, and
// animation keys. Returns the problems found, empty when the file is valid.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace narrowgap::test {

struct GlbFile {
  nlohmann::json doc;
  std::string bin;
};

// Splits a .glb into its JSON and binary chunks; problems go to `errors`.
GlbFile parseGlb(const std::string& bytes, std::vector<std::string>& errors);

std::vector<std::string> validateGlb(const std::string& bytes);

// The floats of a float accessor, element-major (no sparse accessors).
std::vector<float> accessorFloats(const GlbFile& file, int accessor);

}  // namespace narrowgap::test

// A YAML document as a tree whose every node knows where it was written: the
// file and line, or the --set override it came from. The study reader works
// on this tree, not on YAML::Node, so that a scene include and --set values
// can be spliced in while every later message still names the right source.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "narrowgap/source_location.h"
#include "narrowgap/study/limits.h"

namespace narrowgap::study_detail {

// Where a node was written. For a file: the file as named and a 1-based line.
// For a --set value: source is "--set KEY" and line is 0.
struct Origin {
  std::string source;
  int line = 0;

  SourceLocation where() const { return {source, line}; }
  bool fromOverride() const { return line == 0 && source.rfind("--set ", 0) == 0; }
};

struct SourceNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };

  Kind kind = Kind::kNull;
  std::string key;                   // this node's key in its parent map; empty otherwise
  std::string scalar;                // kScalar only, as written
  bool quoted = false;               // kScalar written in quotes (a string, never a number)
  std::vector<SourceNode> children;  // map entries in written order, or sequence items
  Origin origin;                     // for a map entry: the line of its key

  bool isMap() const { return kind == Kind::kMap; }
  bool isSequence() const { return kind == Kind::kSequence; }
  bool isScalar() const { return kind == Kind::kScalar; }
  bool isNull() const { return kind == Kind::kNull; }

  const SourceNode* find(const std::string& child_key) const;
  SourceNode* find(const std::string& child_key);
  // Replaces the entry with this key, or appends one.
  SourceNode& set(const std::string& child_key, SourceNode value);
  void erase(const std::string& child_key);

  // What the node is, for "got ..." in messages: the scalar, "a map", "a list of 3", "nothing".
  std::string describe() const;
};

// Parses YAML text into a tree whose nodes all have `source` as their origin
// (with their line when `with_lines`); `key` is the dotted key of the tree's
// root, for messages. A syntax error, a duplicate key, a non-scalar map key,
// or text past the YAML limits (checkYamlText: depth, aliases, nodes, UTF-8)
// throws InputError naming `source` and the line.
SourceNode parseYaml(const std::string& text, const std::string& source, bool with_lines, const std::string& key,
                     const InputLimits& limits = {});

// Reads and parses a YAML file; `source` names it in messages (the path as the
// user would recognise it). A missing, unreadable or non-regular file, or one
// past limits.file_size_bytes, throws InputError naming `source`; callers
// that can name the key asking for the file check that it exists first.
SourceNode parseYamlFile(const std::filesystem::path& file, const std::string& source, const InputLimits& limits = {});

}  // namespace narrowgap::study_detail

#include "overrides.h"

#include <charconv>

#include "narrowgap/error.h"
#include "narrowgap/study/yaml_input.h"

namespace narrowgap::study_detail {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string join(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i ? "." : "") + parts[i];
  return out;
}

bool isStackEntry(const std::vector<std::string>& path, std::size_t depth) {
  return depth == 2 && path[0] == "stack" && (path[1] == "collision" || path[1] == "ik" || path[1] == "planner");
}

SourceNode emptyMap(const Origin& origin) {
  SourceNode map;
  map.kind = SourceNode::Kind::kMap;
  map.origin = origin;
  return map;
}

// A list index in [0, size]; size appends.
std::size_t listIndex(const SourceNode& list, const Override& o, std::size_t depth) {
  const std::string& part = o.path[depth];
  std::size_t index = 0;
  const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (ec != std::errc() || ptr != part.data() + part.size() || index > list.children.size()) {
    throw InputError("--set " + o.key, 0, join(o.path, depth + 1),
                     "expected a list index in [0, " + std::to_string(list.children.size()) + "], got " + part);
  }
  return index;
}

}  // namespace

Override parseOverride(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos) throw InputError("--set", 0, "", "expected KEY=VALUE, got \"" + argument + "\"");
  Override out;
  out.key = trim(argument.substr(0, eq));
  if (out.key.empty()) throw InputError("--set", 0, "", "expected KEY=VALUE, got \"" + argument + "\"");
  if (const std::size_t at = invalidUtf8At(out.key); at != std::string::npos) {
    throw InputError("--set", 0, "", "KEY: " + invalidUtf8Message(out.key, at));
  }
  const std::string source = "--set " + out.key;
  std::size_t start = 0;
  while (true) {
    const auto dot = out.key.find('.', start);
    out.path.push_back(out.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (out.path.back().empty()) {
      throw InputError(source, 0, out.key, "expected a dotted key such as parameters.threads, got an empty part");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  out.value = parseYaml(argument.substr(eq + 1), source, false, out.key);
  return out;
}

void applyOverride(SourceNode& root, const Override& o) {
  const Origin origin{"--set " + o.key, 0};
  SourceNode* node = &root;
  for (std::size_t depth = 0; depth < o.path.size(); ++depth) {
    if (node->isNull())
      *node = [&] {
        SourceNode m = emptyMap(node->origin);
        m.key = node->key;
        return m;
      }();
    if (node->isScalar() && isStackEntry(o.path, depth)) {
      // `collision: fcl` -> `collision: {plugin: fcl}`, so that its options can be set.
      SourceNode plugin = *node;
      SourceNode entry = emptyMap(node->origin);
      entry.key = node->key;
      entry.set("plugin", std::move(plugin));
      *node = std::move(entry);
    }
    const bool last = depth + 1 == o.path.size();
    const std::string& part = o.path[depth];
    if (node->isMap()) {
      SourceNode* next = node->find(part);
      if (last) {
        node->set(part, o.value);
        return;
      }
      node = next != nullptr ? next : &node->set(part, emptyMap(origin));
    } else if (node->isSequence()) {
      const std::size_t index = listIndex(*node, o, depth);
      if (index == node->children.size())
        node->children.push_back(last ? o.value : emptyMap(origin));
      else if (last)
        node->children[index] = o.value;
      if (last) return;
      node = &node->children[index];
    } else {
      throw InputError(origin.source, 0, join(o.path, depth),
                       "expected a map or list to set " + part + " in, got " + node->describe());
    }
  }
}

}  // namespace narrowgap::study_detail

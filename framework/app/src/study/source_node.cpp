#include "source_node.h"

#include <yaml-cpp/yaml.h>

#include "narrowgap/error.h"
#include "narrowgap/study/yaml_input.h"

namespace narrowgap::study_detail {

const SourceNode* SourceNode::find(const std::string& child_key) const {
  if (!isMap()) return nullptr;
  for (const auto& child : children) {
    if (child.key == child_key) return &child;
  }
  return nullptr;
}

SourceNode* SourceNode::find(const std::string& child_key) {
  return const_cast<SourceNode*>(static_cast<const SourceNode*>(this)->find(child_key));
}

SourceNode& SourceNode::set(const std::string& child_key, SourceNode value) {
  value.key = child_key;
  if (SourceNode* existing = find(child_key)) {
    *existing = std::move(value);
    return *existing;
  }
  children.push_back(std::move(value));
  return children.back();
}

void SourceNode::erase(const std::string& child_key) {
  std::erase_if(children, [&](const SourceNode& c) { return c.key == child_key; });
}

std::string SourceNode::describe() const {
  switch (kind) {
    case Kind::kNull:
      return "nothing";
    case Kind::kScalar:
      return quoted ? "\"" + scalar + "\"" : (scalar.empty() ? "nothing" : scalar);
    case Kind::kSequence:
      return children.empty() ? "an empty list" : "a list of " + std::to_string(children.size());
    case Kind::kMap:
      return children.empty() ? "an empty map" : "a map";
  }
  return "nothing";
}

namespace {

// yaml-cpp marks are 0-based and -1 for nodes it made up (an empty value).
int lineOf(const YAML::Node& node, int fallback) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

SourceNode convert(const YAML::Node& node, const std::string& source, bool with_lines, int line,
                   const std::string& path) {
  SourceNode out;
  out.origin = Origin{source, with_lines ? line : 0};
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out.kind = SourceNode::Kind::kNull;
      break;
    case YAML::NodeType::Scalar:
      out.kind = SourceNode::Kind::kScalar;
      out.scalar = node.Scalar();
      out.quoted = node.Tag() == "!";  // yaml-cpp tags quoted scalars "!", plain ones "?"
      break;
    case YAML::NodeType::Sequence:
      out.kind = SourceNode::Kind::kSequence;
      for (const auto& item : node) {
        const std::string item_path = (path.empty() ? "" : path + ".") + std::to_string(out.children.size());
        out.children.push_back(convert(item, source, with_lines, lineOf(item, line), item_path));
      }
      break;
    case YAML::NodeType::Map:
      out.kind = SourceNode::Kind::kMap;
      for (const auto& entry : node) {
        const int key_line = lineOf(entry.first, line);
        if (!entry.first.IsScalar()) {
          throw InputError(source, with_lines ? key_line : 0, "", "expected a plain key, got a map or list as key");
        }
        const std::string key = entry.first.Scalar();
        const std::string key_path = path.empty() ? key : path + "." + key;
        if (const SourceNode* first = out.find(key)) {
          const std::string first_at =
              first->origin.line > 0 ? " (first at line " + std::to_string(first->origin.line) + ")" : "";
          throw InputError(source, with_lines ? key_line : 0, key_path,
                           "expected each key once, got it again" + first_at);
        }
        SourceNode child = convert(entry.second, source, with_lines, key_line, key_path);
        child.origin.line = with_lines ? key_line : 0;  // an entry is where its key is written
        child.key = key;
        out.children.push_back(std::move(child));
      }
      break;
  }
  return out;
}

}  // namespace

SourceNode parseYaml(const std::string& text, const std::string& source, bool with_lines, const std::string& key,
                     const InputLimits& limits) {
  checkYamlText(text, source, with_lines, key, limits);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, with_lines && e.mark.line >= 0 ? e.mark.line + 1 : 0, key,
                     "expected valid YAML, got a syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source, with_lines && e.mark.line >= 0 ? e.mark.line + 1 : 0, key,
                     "expected valid YAML, got: " + e.msg);
  }
  return convert(root, source, with_lines, lineOf(root, 1), key);
}

SourceNode parseYamlFile(const std::filesystem::path& file, const std::string& source, const InputLimits& limits) {
  return parseYaml(readYamlText(file, source, limits), source, true, "", limits);
}

}  // namespace narrowgap::study_detail

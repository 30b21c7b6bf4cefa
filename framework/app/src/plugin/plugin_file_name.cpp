#include "plugin_file_name.h"

#include <string_view>

namespace narrowgap::detail {

namespace {

bool nameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

}  // namespace

std::optional<PluginFileName> parsePluginFileName(const std::string& file_name) {
  constexpr std::string_view kPrefix = "libnarrowgap_";
  constexpr std::string_view kSuffix = ".so";
  std::string_view rest = file_name;
  if (rest.size() <= kPrefix.size() + kSuffix.size() || rest.substr(0, kPrefix.size()) != kPrefix ||
      rest.substr(rest.size() - kSuffix.size()) != kSuffix) {
    return std::nullopt;
  }
  rest = rest.substr(kPrefix.size(), rest.size() - kPrefix.size() - kSuffix.size());
  for (const PluginKind kind : {PluginKind::kCollision, PluginKind::kIk, PluginKind::kPlanner}) {
    const std::string kind_prefix = std::string(pluginKindName(kind)) + "_";
    if (rest.size() <= kind_prefix.size() || rest.substr(0, kind_prefix.size()) != kind_prefix) continue;
    const std::string_view name = rest.substr(kind_prefix.size());
    for (const char c : name) {
      if (!nameCharacter(c)) return std::nullopt;
    }
    return PluginFileName{kind, std::string(name)};
  }
  return std::nullopt;
}

const char* pluginFileNamePattern() { return "libnarrowgap_<kind>_<name>.so (<kind>: collision, ik or planner)"; }

}  // namespace narrowgap::detail

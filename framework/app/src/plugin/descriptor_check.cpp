#include "descriptor_check.h"

namespace narrowgap::detail {

std::string apiVersionText(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

std::optional<std::string> refusalReason(const PluginDescriptor& d) {
  const std::string host = apiVersionText(NARROWGAP_API_VERSION_MAJOR, NARROWGAP_API_VERSION_MINOR);
  const std::string plugin = apiVersionText(d.api_major, d.api_minor);
  if (d.api_major != NARROWGAP_API_VERSION_MAJOR) {
    return "built against plugin API " + plugin + ", this host speaks " + host;
  }
  if (d.api_minor > NARROWGAP_API_VERSION_MINOR) {
    return "built against plugin API " + plugin + ", newer than this host's " + host;
  }
  // Only now is the rest of the layout known to be ours.
  if (d.name == nullptr || d.name[0] == '\0') return std::string("descriptor has no name");
  const std::string what = std::string(pluginKindName(d.kind)) + " plugin '" + d.name + "'";
  switch (d.kind) {
    case PluginKind::kCollision:
      if (d.create_collision == nullptr) return what + " has no create_collision factory";
      return std::nullopt;
    case PluginKind::kIk:
      if (d.create_ik == nullptr) return what + " has no create_ik factory";
      return std::nullopt;
    case PluginKind::kPlanner:
      if (d.create_planner == nullptr) return what + " has no create_planner factory";
      return std::nullopt;
  }
  return "plugin '" + std::string(d.name) + "' has unknown kind " + std::to_string(static_cast<std::uint32_t>(d.kind));
}

}  // namespace narrowgap::detail

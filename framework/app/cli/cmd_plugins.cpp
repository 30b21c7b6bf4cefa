// `narrowgap plugins`: what the host found, by kind, and what it refused.
#include <algorithm>
#include <iostream>
#include <system_error>

#include "commands.h"
#include "narrowgap/plugin/registry.h"

namespace narrowgap::cli {

namespace {

void printKind(const PluginRegistry& registry, PluginKind kind, std::ostream& out) {
  std::vector<const LoadedPlugin*> rows;
  for (const auto& name : registry.names(kind)) rows.push_back(registry.find(kind, name));
  out << pluginKindName(kind) << " plugins:\n";
  if (rows.empty()) {
    out << "  (none)\n";
    return;
  }
  std::size_t name_width = 0;
  std::size_t version_width = 0;
  std::size_t summary_width = 0;
  for (const auto* p : rows) {
    name_width = std::max(name_width, p->name.size());
    version_width = std::max(version_width, p->version.size());
    summary_width = std::max(summary_width, p->summary.size());
  }
  for (const auto* p : rows) {
    out << "  " << p->name << std::string(name_width - p->name.size() + 2, ' ') << p->version
        << std::string(version_width - p->version.size() + 2, ' ') << p->summary
        << std::string(summary_width - p->summary.size() + 2, ' ') << p->file.string() << "\n";
  }
}

int pluginsCommand() {
  const std::vector<std::filesystem::path> folders = PluginRegistry::defaultSearchPath();
  PluginRegistry registry;
  registry.discover(folders);
  std::ostream& out = std::cout;
  for (PluginKind kind : {PluginKind::kCollision, PluginKind::kIk, PluginKind::kPlanner})
    printKind(registry, kind, out);
  if (!registry.refused().empty()) {
    out << "refused:\n";
    for (const auto& r : registry.refused()) out << "  " << r.file.string() << ": " << r.reason << "\n";
  }
  out << "search path (build tree, install tree, then NARROWGAP_PLUGIN_PATH):\n";
  for (const auto& folder : folders) {
    std::error_code ec;
    out << "  " << folder.string() << (std::filesystem::is_directory(folder, ec) ? "" : " (missing)") << "\n";
  }
  return kExitPlanFound;
}

}  // namespace

Subcommand addPluginsCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand("plugins", "List the plugins found at run time, by kind, and the refused ones");
  return {app, [] { return pluginsCommand(); }};
}

}  // namespace narrowgap::cli

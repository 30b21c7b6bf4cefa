// Where plugins are looked for: the build tree, the install tree, then
// NARROWGAP_PLUGIN_PATH. The install tree is found from the app library
// actually loaded (dladdr), so a relocated install finds its own plugins.
#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include "narrowgap/plugin/registry.h"

#ifndef NARROWGAP_PLUGIN_BUILD_DIR
#define NARROWGAP_PLUGIN_BUILD_DIR ""
#endif

namespace narrowgap {

namespace {

namespace fs = std::filesystem;

// The folder narrowgap/plugins next to the library this function lives in,
// (libnarrowgap_app), wherever it was installed or copied to.
fs::path pluginFolderNextToAppLibrary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&pluginFolderNextToAppLibrary), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const fs::path library = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  if (ec || library.empty()) return {};
  return library.parent_path() / "narrowgap" / "plugins";
}

void appendOnce(std::vector<fs::path>& folders, const fs::path& folder) {
  if (folder.empty()) return;
  std::error_code ec;
  fs::path normal = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) normal = folder.lexically_normal();
  // "dir/" and "dir" are the same folder.
  if (!normal.has_filename() && normal.has_parent_path()) normal = normal.parent_path();
  for (const auto& f : folders) {
    if (f == normal) return;
  }
  folders.push_back(normal);
}

}  // namespace

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
  std::vector<fs::path> folders;
  // The build tree mirrors the install tree, so the two folders coincide when
  // this library runs from the build tree. An installed copy skips the build
  // tree it was built in: its plugins would shadow the installed ones.
  const fs::path installed = pluginFolderNextToAppLibrary();
  const fs::path built = fs::path(NARROWGAP_PLUGIN_BUILD_DIR);
  if (installed.empty()) appendOnce(folders, built);
  appendOnce(folders, installed);
  if (const char* env = std::getenv("NARROWGAP_PLUGIN_PATH")) {
    const std::string path = env;
    std::size_t begin = 0;
    while (begin <= path.size()) {
      const std::size_t end = std::min(path.find(':', begin), path.size());
      appendOnce(folders, fs::path(path.substr(begin, end - begin)));  // empty entries are skipped
      begin = end + 1;
    }
  }
  return folders;
}

PluginRegistry PluginRegistry::discoverDefault() {
  PluginRegistry registry;
  registry.discover(defaultSearchPath());
  return registry;
}

}  // namespace narrowgap

// The plugin host: finds plugin libraries at run time with dlopen, checks
// their descriptors, and creates backend instances.
//
// Search order: the build tree's plugin folder, the install tree's (the
// folder narrowgap/plugins next to the framework library, which is the same
// relative place in both trees), then each folder of NARROWGAP_PLUGIN_PATH
// (colon-separated) in order. When two libraries offer the same kind and name,
// the first found wins and the later one is listed as refused ("shadowed").
//
// Only files named by the plugin convention, libnarrowgap_<kind>_<name>.so
// (<kind>: collision, ik or planner; <name> as a study writes it), are looked
// at; every other file of a folder is ignored. Before dlopen, a candidate's
// ELF headers are read and checked (an ELF shared library of this machine's
// class, byte order and architecture, its program headers, section table,
// sections and loadable segments inside the file): a truncated or foreign
// file is refused with the reason instead of crashing the host (SIGBUS).
//
// A library that fails those checks or to load, lacks the entry point, was
// built against another API major version (or a newer minor one), or holds
// another kind or name than its file name announces is refused with its file
// and reason; nothing it contains is called beyond the entry point and the two
// version fields. Libraries stay loaded for the life of the process, so
// instances never outlive their code.
//
// Instances come behind checking wrappers (framework/app/src/plugin/checked_backends.h):
// an exception or a non-finite result from a plugin becomes PluginError,
// "plugin NAME failed: ..." (narrowgap/plugin/plugin_error.h).
//
// Threading: discovery is not thread safe; once discovered, the create*()
// calls may be made from any thread.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/plugin.h"
#include "narrowgap/plugin/plugin_error.h"
#include "narrowgap/source_location.h"

namespace narrowgap {

struct LoadedPlugin {
  PluginKind kind;
  std::string name;
  std::string version;
  std::string summary;
  std::filesystem::path file;
  const PluginDescriptor* descriptor = nullptr;
};

struct RefusedPlugin {
  std::filesystem::path file;
  std::string reason;
};

class PluginRegistry {
 public:
  // The default search folders, in order, as described above.
  static std::vector<std::filesystem::path> defaultSearchPath();

  // A registry filled from defaultSearchPath().
  static PluginRegistry discoverDefault();

  // Loads every plugin file (libnarrowgap_<kind>_<name>.so) in each folder, in
  // the given order, in file name order within a folder; folders that do not
  // exist are skipped.
  void discover(const std::vector<std::filesystem::path>& folders);
  // Loads one library file; refused files (including one not named by the
  // convention) land in refused().
  void load(const std::filesystem::path& file);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  const std::vector<RefusedPlugin>& refused() const { return refused_; }
  const LoadedPlugin* find(PluginKind kind, const std::string& name) const;
  // Names of the loaded plugins of one kind, sorted.
  std::vector<std::string> names(PluginKind kind) const;

  // Throws InputError naming `where` (the study key's place, may be empty),
  // the available plugins of that kind and the nearest name.
  const LoadedPlugin& require(PluginKind kind, const std::string& name, const SourceLocation& where = {}) const;

  // Create instances, each behind a checking wrapper. Unknown names and bad
  // options throw InputError; any other exception from the factory, or no
  // instance, throws PluginError naming the plugin and its file.
  std::unique_ptr<CollisionWorld> createCollision(const std::string& name, const CollisionSetup& setup,
                                                  const PluginOptions& options) const;
  std::unique_ptr<IkSolver> createIk(const std::string& name, const IkSetup& setup, const PluginOptions& options) const;
  std::unique_ptr<PathPlanner> createPlanner(const std::string& name, const PlannerSetup& setup,
                                             const PluginOptions& options) const;

 private:
  std::vector<LoadedPlugin> plugins_;
  std::vector<RefusedPlugin> refused_;
};

}  // namespace narrowgap

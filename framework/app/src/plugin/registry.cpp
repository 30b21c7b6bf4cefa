#include "narrowgap/plugin/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <charconv>
#include <exception>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "../messages/did_you_mean.h"
#include "checked_backends.h"
#include "descriptor_check.h"
#include "elf_check.h"
#include "narrowgap/error.h"
#include "narrowgap/plugin/plugin_error.h"
#include "plugin_file_name.h"

namespace narrowgap {

namespace {

namespace fs = std::filesystem;

using EntryPoint = const PluginDescriptor* (*)();

fs::path normalFile(const fs::path& file) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(file, ec), ec);
  return ec ? file : out;
}

std::string kindKey(PluginKind kind) { return std::string("stack.") + pluginKindName(kind); }

// Runs a factory, turning its exceptions into the host's: bad options become
// InputError at the option's place in the study, anything else a PluginError
// that names the plugin and its file. A null instance is a plugin bug.
template <typename Instance, typename Call>
std::unique_ptr<Instance> createGuarded(const LoadedPlugin& plugin, Call&& call) {
  const std::string creating =
      "creating a " + std::string(pluginKindName(plugin.kind)) + " instance (" + plugin.file.string() + ")";
  std::unique_ptr<Instance> instance;
  try {
    instance = call();
  } catch (const OptionsError& e) {
    std::string message = e.what();
    const std::string prefix = e.key() + ": ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());  // the key goes in the key field
    throw InputError(e.location(), kindKey(plugin.kind) + ".options." + e.key(), message);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(plugin.name, creating + ": " + e.what());
  } catch (...) {
    throw PluginError(plugin.name, creating + ": an exception that is not a std::exception");
  }
  if (!instance) throw PluginError(plugin.name, creating + ": the factory returned no instance");
  return instance;
}

}  // namespace

void PluginRegistry::discover(const std::vector<fs::path>& folders) {
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path& file = it->path();
      // Only files named by the convention: a folder of other libraries
      // (/usr/lib) loads nothing.
      if (!detail::parsePluginFileName(file.filename().string())) continue;
      std::error_code type_ec;
      if (!fs::is_regular_file(file, type_ec)) continue;  // follows symbolic links
      files.push_back(file);
    }
    if (ec) {
      refused_.push_back({folder, "cannot list folder: " + ec.message()});
      continue;
    }
    std::sort(files.begin(), files.end());  // a stable order decides who shadows whom
    for (const auto& file : files) load(file);
  }
}

void PluginRegistry::load(const fs::path& given) {
  const fs::path file = normalFile(given);
  // The same file reached twice (two folders, a symbolic link) is one plugin.
  for (const auto& p : plugins_) {
    if (p.file == file) return;
  }
  for (const auto& r : refused_) {
    if (r.file == file) return;
  }
  const auto refuse = [&](std::string reason) { refused_.push_back({file, std::move(reason)}); };

  const std::optional<detail::PluginFileName> named = detail::parsePluginFileName(file.filename().string());
  if (!named) return refuse(std::string("not named ") + detail::pluginFileNamePattern());
  // dlopen maps the file as its headers say; a truncated or foreign file
  // would crash the host (SIGBUS) instead of failing, so check them first.
  if (auto reason = detail::elfRefusalReason(file)) return refuse(*reason);

  // Refused libraries stay loaded too: dlclose would run their destructors and
  // may leave exit handlers pointing into unmapped code.
  dlerror();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    return refuse(std::string("cannot load: ") + (error != nullptr ? error : "unknown dlopen error"));
  }
  dlerror();
  void* symbol = dlsym(handle, NARROWGAP_PLUGIN_ENTRY_POINT_NAME);
  if (symbol == nullptr) {
    return refuse("not a narrowgap plugin: no entry point " NARROWGAP_PLUGIN_ENTRY_POINT_NAME);
  }
  const PluginDescriptor* descriptor = nullptr;
  try {
    descriptor = reinterpret_cast<EntryPoint>(symbol)();
  } catch (const std::exception& e) {
    return refuse(std::string("entry point " NARROWGAP_PLUGIN_ENTRY_POINT_NAME " threw: ") + e.what());
  } catch (...) {
    return refuse("entry point " NARROWGAP_PLUGIN_ENTRY_POINT_NAME " threw an unknown exception");
  }
  if (descriptor == nullptr) return refuse("entry point " NARROWGAP_PLUGIN_ENTRY_POINT_NAME " returned null");
  if (auto reason = detail::refusalReason(*descriptor)) return refuse(*reason);

  const std::string name = descriptor->name;
  if (descriptor->kind != named->kind || name != named->name) {
    return refuse("its file name announces " + std::string(pluginKindName(named->kind)) + " plugin '" + named->name +
                  "' but it holds " + pluginKindName(descriptor->kind) + " plugin '" + name + "'");
  }
  if (const LoadedPlugin* first = find(descriptor->kind, name)) {
    return refuse(std::string(pluginKindName(descriptor->kind)) + " plugin '" + name + "' is shadowed by " +
                  first->file.string());
  }
  plugins_.push_back(LoadedPlugin{descriptor->kind, name, descriptor->version != nullptr ? descriptor->version : "",
                                  descriptor->summary != nullptr ? descriptor->summary : "", file, descriptor});
}

const LoadedPlugin* PluginRegistry::find(PluginKind kind, const std::string& name) const {
  for (const auto& p : plugins_) {
    if (p.kind == kind && p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> PluginRegistry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& p : plugins_) {
    if (p.kind == kind) out.push_back(p.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const LoadedPlugin& PluginRegistry::require(PluginKind kind, const std::string& name,
                                            const SourceLocation& where) const {
  if (const LoadedPlugin* p = find(kind, name)) return *p;
  const std::string kind_name = pluginKindName(kind);
  const std::vector<std::string> available = names(kind);
  std::string message = "unknown " + kind_name + " plugin '" + name + "'; ";
  if (available.empty()) {
    message += "no " + kind_name + " plugins were found (see `narrowgap plugins`)";
  } else {
    message += "available:";
    for (std::size_t i = 0; i < available.size(); ++i) message += (i == 0 ? " " : ", ") + available[i];
    const std::string nearest = detail::closestMatch(name, available);
    if (!nearest.empty()) message += "; did you mean " + nearest + "?";
  }
  // A plugin that failed to load is the likelier cause than a typo.
  if (!refused_.empty()) {
    message += " (" + std::to_string(refused_.size()) + " plugin file" + (refused_.size() == 1 ? " was" : "s were") +
               " refused; see `narrowgap plugins`)";
  }
  throw InputError(where, kindKey(kind) + ".plugin", message);
}

std::unique_ptr<CollisionWorld> PluginRegistry::createCollision(const std::string& name, const CollisionSetup& setup,
                                                                const PluginOptions& options) const {
  const LoadedPlugin& p = require(PluginKind::kCollision, name);
  return detail::checkedCollision(
      createGuarded<CollisionWorld>(p, [&] { return p.descriptor->create_collision(setup, options); }), p.name, setup);
}

std::unique_ptr<IkSolver> PluginRegistry::createIk(const std::string& name, const IkSetup& setup,
                                                   const PluginOptions& options) const {
  const LoadedPlugin& p = require(PluginKind::kIk, name);
  return detail::checkedIk(createGuarded<IkSolver>(p, [&] { return p.descriptor->create_ik(setup, options); }), p.name);
}

std::unique_ptr<PathPlanner> PluginRegistry::createPlanner(const std::string& name, const PlannerSetup& setup,
                                                           const PluginOptions& options) const {
  const LoadedPlugin& p = require(PluginKind::kPlanner, name);
  return detail::checkedPlanner(
      createGuarded<PathPlanner>(p, [&] { return p.descriptor->create_planner(setup, options); }), p.name);
}

}  // namespace narrowgap

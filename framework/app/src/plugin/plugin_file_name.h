// The plugin file naming convention: libnarrowgap_<kind>_<name>.so, where
// <kind> is collision, ik or planner and <name> is the plugin's name as a
// study writes it (letters, digits, '_' and '-'). narrowgap_add_plugin(<kind>_<name>)
// gives exactly that file. Discovery looks at no other file, so a folder such
// as /usr/lib on NARROWGAP_PLUGIN_PATH costs nothing and loads nothing.
#pragma once

#include <optional>
#include <string>

#include "narrowgap/plugin.h"

namespace narrowgap::detail {

struct PluginFileName {
  PluginKind kind;
  std::string name;
};

// The kind and name a file name announces, or nothing when it does not follow
// the convention. `file_name` is the last component only.
std::optional<PluginFileName> parsePluginFileName(const std::string& file_name);

// "libnarrowgap_<kind>_<name>.so (<kind>: collision, ik or planner)", for messages.
const char* pluginFileNamePattern();

}  // namespace narrowgap::detail

// The checks a plugin file must pass before the host hands it to dlopen.
//
// dlopen maps a library's segments straight from the file; a file cut short
// (a copy interrupted, a full disk) maps pages past its end, and the first
// touch of one kills the process with SIGBUS before dlopen can return an
// error. So the host reads the ELF headers itself first and refuses a file
// that is not an ELF shared library for this machine, or whose program
// headers, section header table, sections or loadable segments do not lie
// within the file's size.
//
// What this cannot catch: a file changed between this check and dlopen, and a
// complete library whose code is wrong. A library the plugin depends on
// (DT_NEEDED) is loaded by the dynamic loader without this check.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace narrowgap::detail {

// Why `file` cannot be loaded into this process, or nothing when its headers
// are complete and for this machine. Never throws for a bad file.
std::optional<std::string> elfRefusalReason(const std::filesystem::path& file);

}  // namespace narrowgap::detail

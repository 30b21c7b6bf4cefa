// The checks a plugin descriptor must pass before the host uses it.
#pragma once

#include <optional>
#include <string>

#include "narrowgap/plugin.h"

namespace narrowgap::detail {

// Why the host refuses this descriptor, or nothing when it is usable. Reads
// api_major and api_minor first and nothing else when they do not match.
std::optional<std::string> refusalReason(const PluginDescriptor& descriptor);

// "1.0".
std::string apiVersionText(std::uint32_t major, std::uint32_t minor);

}  // namespace narrowgap::detail

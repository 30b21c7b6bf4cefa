// Plugin API version and symbol visibility.
//
// The API version is compiled into every plugin descriptor. The host refuses a
// plugin whose major version differs from its own (the binary layout of the
// interfaces may have changed); a plugin with a newer minor version than the
// host is refused as well, an older minor version is accepted.
#pragma once

#define NARROWGAP_API_VERSION_MAJOR 1
#define NARROWGAP_API_VERSION_MINOR 0

#if defined(_WIN32)
#define NARROWGAP_EXPORT __declspec(dllexport)
#else
#define NARROWGAP_EXPORT __attribute__((visibility("default")))
#endif

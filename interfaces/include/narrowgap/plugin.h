// The plugin descriptor: what a backend library exports.
//
// A plugin is a shared library that exports one C entry point,
// `narrowgap_plugin_descriptor`, returning a pointer to a static
// PluginDescriptor. The host reads api_major / api_minor first (their position
// is frozen for every API version) and refuses the library before touching any
// other field when they do not match its own. The factory then creates as many
// instances as the host needs (one per thread, or clone()s of one).
//
// Factories throw OptionsError for bad options and std::exception for other
// failures; the host catches both. A plugin must never abort the process.
//
// Writing a plugin: implement the interface, then in one .cpp file
//   NARROWGAP_REGISTER_COLLISION_PLUGIN("mine", "1.2.0", "what it is", MyWorld)
// where MyWorld has a constructor MyWorld(const CollisionSetup&, const PluginOptions&).
// Likewise NARROWGAP_REGISTER_IK_PLUGIN (constructor (const IkSetup&, const
// PluginOptions&)) and NARROWGAP_REGISTER_PLANNER_PLUGIN ((const PlannerSetup&,
// const PluginOptions&)).
#pragma once

#include <cstdint>
#include <memory>

#include "narrowgap/api.h"
#include "narrowgap/collision_world.h"
#include "narrowgap/ik_solver.h"
#include "narrowgap/options.h"
#include "narrowgap/path_planner.h"

namespace narrowgap {

enum class PluginKind : std::uint32_t { kCollision = 1, kIk = 2, kPlanner = 3 };

inline const char* pluginKindName(PluginKind kind) {
  switch (kind) {
    case PluginKind::kCollision:
      return "collision";
    case PluginKind::kIk:
      return "ik";
    case PluginKind::kPlanner:
      return "planner";
  }
  return "unknown";
}

using CollisionFactory = std::unique_ptr<CollisionWorld> (*)(const CollisionSetup&, const PluginOptions&);
using IkFactory = std::unique_ptr<IkSolver> (*)(const IkSetup&, const PluginOptions&);
using PlannerFactory = std::unique_ptr<PathPlanner> (*)(const PlannerSetup&, const PluginOptions&);

struct PluginDescriptor {
  // Frozen layout: these two come first in every API version.
  std::uint32_t api_major = NARROWGAP_API_VERSION_MAJOR;
  std::uint32_t api_minor = NARROWGAP_API_VERSION_MINOR;
  // Valid only when api_major matches the host's.
  PluginKind kind = PluginKind::kCollision;
  const char* name = "";                        // as written in a study's stack, e.g. "fcl"
  const char* version = "";                     // the plugin's own version, e.g. "0.1.0"
  const char* summary = "";                     // one line, e.g. "FCL 0.7 with libccd"
  CollisionFactory create_collision = nullptr;  // set for kCollision
  IkFactory create_ik = nullptr;                // set for kIk
  PlannerFactory create_planner = nullptr;      // set for kPlanner
};

}  // namespace narrowgap

#define NARROWGAP_PLUGIN_ENTRY_POINT narrowgap_plugin_descriptor
#define NARROWGAP_PLUGIN_ENTRY_POINT_NAME "narrowgap_plugin_descriptor"

#define NARROWGAP_DETAIL_REGISTER_PLUGIN(KIND, FIELD, SETUP, IFACE, NAME, VERSION, SUMMARY, CLASS)     \
  extern "C" NARROWGAP_EXPORT const ::narrowgap::PluginDescriptor* NARROWGAP_PLUGIN_ENTRY_POINT() {    \
    static const ::narrowgap::PluginDescriptor descriptor = [] {                                       \
      ::narrowgap::PluginDescriptor d;                                                                 \
      d.kind = ::narrowgap::PluginKind::KIND;                                                          \
      d.name = NAME;                                                                                   \
      d.version = VERSION;                                                                             \
      d.summary = SUMMARY;                                                                             \
      d.FIELD = [](const ::narrowgap::SETUP& setup,                                                    \
                   const ::narrowgap::PluginOptions& options) -> std::unique_ptr<::narrowgap::IFACE> { \
        return std::make_unique<CLASS>(setup, options);                                                \
      };                                                                                               \
      return d;                                                                                        \
    }();                                                                                               \
    return &descriptor;                                                                                \
  }

#define NARROWGAP_REGISTER_COLLISION_PLUGIN(NAME, VERSION, SUMMARY, CLASS)                                      \
  NARROWGAP_DETAIL_REGISTER_PLUGIN(kCollision, create_collision, CollisionSetup, CollisionWorld, NAME, VERSION, \
                                   SUMMARY, CLASS)
#define NARROWGAP_REGISTER_IK_PLUGIN(NAME, VERSION, SUMMARY, CLASS) \
  NARROWGAP_DETAIL_REGISTER_PLUGIN(kIk, create_ik, IkSetup, IkSolver, NAME, VERSION, SUMMARY, CLASS)
#define NARROWGAP_REGISTER_PLANNER_PLUGIN(NAME, VERSION, SUMMARY, CLASS) \
  NARROWGAP_DETAIL_REGISTER_PLUGIN(kPlanner, create_planner, PlannerSetup, PathPlanner, NAME, VERSION, SUMMARY, CLASS)

// Cases the fcl and ode backends' own tests share: the options both take
// (broadphase, solid_meshes), the bad geometry both refuse, and empty scenes
// and point queries. Each is a function a backend's TEST calls with its
// plugin file and its tolerance; what differs between backends stays in
// their own test files, which are in this namespace too.
#pragma once

#include <memory>
#include <string>

#include "narrowgap/collision_world.h"
#include "narrowgap/conformance/collision_builders.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_tests {

// The vocabulary of the backends' tests, which live in this namespace.
using conformance::at;
using conformance::bodyOf;
using conformance::only;
using conformance::sceneOf;
using Eigen::Isometry3d;
using Eigen::Vector3d;

// A world of the plugin library `plugin_file` on this scene and body.
std::unique_ptr<CollisionWorld> makeWorld(const std::string& plugin_file, std::shared_ptr<SceneGeometry> scene,
                                          std::shared_ptr<BodyGeometry> body, const PluginOptions& options = {});

// A misspelt key is refused with its key, its place in the study file and a
// message that offers `offered`; a malformed solid_meshes is refused.
void expectUnknownAndMalformedOptionsRejected(const std::string& plugin_file, const std::string& misspelt,
                                              const std::string& offered);

// solid_meshes=false reads a closed box mesh as a surface, the default as a solid.
void expectSolidMeshesOffTreatsClosedMeshesAsSurfaces(const std::string& plugin_file, double tolerance_mm);

// Meshes and cylinders in the body, bad sizes, empty meshes, a wrong number of
// poses and a self pair naming a missing shape throw std::invalid_argument.
void expectBadGeometryThrows(const std::string& plugin_file);

// An empty scene answers nothing and frees everything; a capsule of length 0
// is a sphere; a segment that is a point on a mesh's surface hits it.
void expectEmptySceneAndPointQueries(const std::string& plugin_file, double tolerance_mm);

}  // namespace narrowgap::collision_tests

// The collision conformance suite on the fcl plugin library.
#include "narrowgap/conformance/collision_suite.h"

INSTANTIATE_COLLISION_CONFORMANCE(Fcl,
                                  narrowgap::conformance::CollisionBackend{
                                      "fcl", narrowgap::conformance::loadCollisionFactory(NARROWGAP_FCL_PLUGIN_FILE),
                                      1e-6});

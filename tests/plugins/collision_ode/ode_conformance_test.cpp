// The collision conformance suite on the ode plugin library, with the
// tolerances this backend reaches (measured; docs/collision_ode.md).
#include "narrowgap/conformance/collision_suite.h"

INSTANTIATE_COLLISION_CONFORMANCE(Ode,
                                  narrowgap::conformance::CollisionBackend{
                                      "ode", narrowgap::conformance::loadCollisionFactory(NARROWGAP_ODE_PLUGIN_FILE),
                                      1e-5, 1e-5});

// Registers the ode collision backend with the plugin host.
#include "narrowgap/plugin.h"
#include "ode_world.h"

NARROWGAP_REGISTER_COLLISION_PLUGIN("ode", "0.1.0", "ODE 0.16 contacts on inflated swept spheres",
                                    narrowgap::collision_ode::OdeWorld)

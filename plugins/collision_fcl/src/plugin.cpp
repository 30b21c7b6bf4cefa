// Registers the fcl collision backend with the plugin host.
#include "narrowgap/plugin.h"
#include "fcl_world.h"

NARROWGAP_REGISTER_COLLISION_PLUGIN("fcl", "0.1.0", "FCL 0.7 with libccd", narrowgap::collision_fcl::FclWorld)

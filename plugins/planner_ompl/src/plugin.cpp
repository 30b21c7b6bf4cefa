// Registers the ompl planner backend with the plugin host.
#include "narrowgap/plugin.h"

#include "ompl_planner.h"

NARROWGAP_REGISTER_PLANNER_PLUGIN("ompl", "0.1.0", "OMPL 1.5 sphere path planner", narrowgap::planner_ompl::OmplPlanner)

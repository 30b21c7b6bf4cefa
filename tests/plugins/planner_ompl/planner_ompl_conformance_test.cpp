// The planner conformance suite on the ompl plugin library, once per algorithm.
#include "narrowgap/conformance/planner_suite.h"

namespace {
using narrowgap::conformance::PlannerBackend;
const auto kFactory = narrowgap::conformance::plannerFactoryFromPlugin(NARROWGAP_PLANNER_OMPL_PLUGIN);
}  // namespace

INSTANTIATE_PLANNER_CONFORMANCE(Default, PlannerBackend{"ompl", kFactory, {}});
INSTANTIATE_PLANNER_CONFORMANCE(RRTstar, PlannerBackend{"ompl_RRTstar", kFactory, {{"algorithm", "RRTstar"}}});
INSTANTIATE_PLANNER_CONFORMANCE(BITstar, PlannerBackend{"ompl_BITstar", kFactory, {{"algorithm", "BITstar"}}});
INSTANTIATE_PLANNER_CONFORMANCE(PRMstar, PlannerBackend{"ompl_PRMstar", kFactory, {{"algorithm", "PRMstar"}}});

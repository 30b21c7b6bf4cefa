// The planner conformance suite on the grid plugin library: one line per
// option set, with this planner's tolerances (it keeps more clearance in the
// corridor than the suite's default asks, and returns "no path" well within
// the time limit; the solvable cases get a generous limit, for slow or
// sanitized builds: it plans them in about a second).
#include "narrowgap/conformance/planner_suite.h"

namespace {
using narrowgap::conformance::PlannerBackend;
const auto kFactory = narrowgap::conformance::plannerFactoryFromPlugin(GRID_PLANNER_PLUGIN);
}  // namespace

INSTANTIATE_PLANNER_CONFORMANCE(Default, PlannerBackend{.name = "grid",
                                                        .factory = kFactory,
                                                        .options = {},
                                                        .time_limit_s = 10.0,
                                                        .no_path_time_limit_s = 0.5,
                                                        .time_slack_s = 0.5,
                                                        .corridor_min_clearance_mm = 11.5});
INSTANTIATE_PLANNER_CONFORMANCE(Unshortened, PlannerBackend{.name = "grid_no_shortcut",
                                                            .factory = kFactory,
                                                            .options = {{"shortcut", "false"}},
                                                            .time_limit_s = 10.0,
                                                            .no_path_time_limit_s = 0.5,
                                                            .time_slack_s = 0.5,
                                                            .corridor_min_clearance_mm = 10.0});

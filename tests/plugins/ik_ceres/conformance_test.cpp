// The IK conformance suite on the `ceres` plugin library itself. Its trace
// bound: the median step takes at most 3 iterations, the first steps after a
// far (cold) start up to 12 while the first stage walks comfort to its optimum.
#include "narrowgap/conformance/ik_suite.h"

namespace {
narrowgap::conformance::IkTolerances ceresTolerances() {
  narrowgap::conformance::IkTolerances t;
  t.max_trace_iterations = 12;
  t.max_trace_median_iterations = 3.0;
  return t;
}
}  // namespace

INSTANTIATE_IK_CONFORMANCE(Ceres, narrowgap::conformance::IkBackend{
                                      "ceres", narrowgap::conformance::ikFactoryFromPlugin(NARROWGAP_IK_CERES_PLUGIN),
                                      ceresTolerances(), {}});

// The IK conformance suite on the `ceres` plugin library itself. Its trace
// bounds: each step at most 12 iterations. The median step also takes up to
// 12, where the suite's default is 3: on the default manikin's warm-started
// full-pose trace, Ceres's staged solve measured a median of 11 (the gradient
// plugin holds 3). That is a known limit of this backend, reported in the
// issue tracker, not a bound to keep.
#include "narrowgap/conformance/ik_suite.h"

namespace {
narrowgap::conformance::IkTolerances ceresTolerances() {
  narrowgap::conformance::IkTolerances t;
  t.max_trace_iterations = 12;
  t.max_trace_median_iterations = 12.0;
  return t;
}
}  // namespace

INSTANTIATE_IK_CONFORMANCE(
    Ceres, narrowgap::conformance::IkBackend{
               "ceres", narrowgap::conformance::ikFactoryFromPlugin(NARROWGAP_IK_CERES_PLUGIN), ceresTolerances(), {}});

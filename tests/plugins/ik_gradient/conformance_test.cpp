// The IK conformance suite on the `gradient` plugin library itself, with the
// interface's default tolerances.
#include "narrowgap/conformance/ik_suite.h"

INSTANTIATE_IK_CONFORMANCE(
    Gradient, narrowgap::conformance::IkBackend{
                  "gradient", narrowgap::conformance::ikFactoryFromPlugin(NARROWGAP_IK_GRADIENT_PLUGIN), {}, {}});

// The IK conformance suite on the `ceres` plugin library itself.
#include "narrowgap/conformance/ik_suite.h"

INSTANTIATE_IK_CONFORMANCE(Ceres, narrowgap::conformance::IkBackend{
                                      "ceres", narrowgap::conformance::ikFactoryFromPlugin(NARROWGAP_IK_CERES_PLUGIN),
                                      narrowgap::conformance::IkTolerances{}, {}});

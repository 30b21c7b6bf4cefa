// Registration of the `ceres` IK backend.
#include "narrowgap/plugin.h"
#include "ceres_ik.h"

NARROWGAP_REGISTER_IK_PLUGIN("ceres", "0.1.0", "Ceres 2.1 bounded least squares", narrowgap::ik_ceres::CeresIk)

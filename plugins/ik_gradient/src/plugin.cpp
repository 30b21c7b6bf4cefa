// The plugin's one entry point: `gradient` in a study's stack.
#include "narrowgap/plugin.h"
#include "gradient_ik.h"

NARROWGAP_REGISTER_IK_PLUGIN("gradient", "0.1.0", "Damped least squares with null-space objectives (Eigen)",
                             narrowgap::ik_gradient::GradientIk)

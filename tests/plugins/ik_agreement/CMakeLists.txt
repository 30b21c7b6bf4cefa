# ceres and gradient on the same problems, through the plugin host.
narrowgap_add_test(ik_agreement_test
  SOURCES ik_agreement_test.cpp
  LIBRARIES narrowgap::conformance_ik_cases narrowgap::framework
  LABELS integration ik)
add_dependencies(ik_agreement_test narrowgap_ik_ceres narrowgap_ik_gradient)

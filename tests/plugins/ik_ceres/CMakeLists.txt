# Tests of the `ceres` IK backend: the conformance suite on the real plugin
# file, and ceres-specific tests on the solver library.
if(NOT TARGET narrowgap_ik_ceres)
  return()
endif()
narrowgap_add_test(ik_ceres_conformance_test
  SOURCES conformance_test.cpp
  LIBRARIES narrowgap::conformance_ik
  LABELS ik ceres conformance)
target_compile_definitions(ik_ceres_conformance_test PRIVATE
  NARROWGAP_IK_CERES_PLUGIN="$<TARGET_FILE:narrowgap_ik_ceres>")
add_dependencies(ik_ceres_conformance_test narrowgap_ik_ceres)

narrowgap_add_test(ik_ceres_test
  SOURCES ceres_ik_test.cpp ik_cost_jacobian_test.cpp
  LIBRARIES narrowgap_ik_ceres_core narrowgap::conformance_ik_cases
  LABELS ik ceres)

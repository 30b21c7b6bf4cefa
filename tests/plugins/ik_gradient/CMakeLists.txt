# Tests of the gradient IK backend: the conformance suite on the plugin file,
# and tests of the solver's parts and behaviour on a small manikin of its own
# (support/), with the conformance suite's closed-form collision world and
# its checks (narrowgap/conformance/ik_cases.h).
add_library(narrowgap_ik_gradient_test_support STATIC
  support/test_manikin.cpp)
target_include_directories(narrowgap_ik_gradient_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(narrowgap_ik_gradient_test_support PUBLIC narrowgap::framework)
narrowgap_project_target(narrowgap_ik_gradient_test_support)

set(ik_gradient_test_libs narrowgap_ik_gradient_core narrowgap_ik_gradient_test_support narrowgap::conformance_ik_cases)
narrowgap_add_test(ik_gradient_parts_test SOURCES parts_test.cpp LIBRARIES ${ik_gradient_test_libs}
                   LABELS ik_gradient)
narrowgap_add_test(ik_gradient_solve_test SOURCES solve_test.cpp LIBRARIES ${ik_gradient_test_libs}
                   LABELS ik_gradient)
narrowgap_add_test(ik_gradient_avoidance_test SOURCES avoidance_test.cpp LIBRARIES ${ik_gradient_test_libs}
                   LABELS ik_gradient)
narrowgap_add_test(ik_gradient_allocation_test SOURCES allocation_test.cpp LIBRARIES ${ik_gradient_test_libs}
                   LABELS ik_gradient)
narrowgap_add_test(ik_gradient_conformance_test SOURCES conformance_test.cpp LIBRARIES narrowgap::conformance_ik
                   LABELS ik_gradient conformance)
target_compile_definitions(ik_gradient_conformance_test PRIVATE
  NARROWGAP_IK_GRADIENT_PLUGIN="$<TARGET_FILE:narrowgap_ik_gradient>")
add_dependencies(ik_gradient_conformance_test narrowgap_ik_gradient)

narrowgap_add_test(ik_gradient_plugin_test SOURCES plugin_test.cpp
                   LIBRARIES narrowgap_ik_gradient_test_support narrowgap::conformance_ik_cases
                   LABELS ik_gradient)
target_compile_definitions(ik_gradient_plugin_test PRIVATE
  NARROWGAP_IK_GRADIENT_PLUGIN="$<TARGET_FILE:narrowgap_ik_gradient>")
add_dependencies(ik_gradient_plugin_test narrowgap_ik_gradient)

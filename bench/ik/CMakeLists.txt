# IK benchmark (Release builds): the ceres and gradient plugins side by side,
# each through its library file, on the IK conformance suite's reference manikins.
if(TARGET narrowgap_ik_ceres AND TARGET narrowgap_ik_gradient AND TARGET narrowgap_conformance_ik)
  add_executable(ik_bench ik_bench.cpp)
  target_link_libraries(ik_bench PRIVATE narrowgap::conformance_ik narrowgap::framework benchmark::benchmark)
  target_compile_definitions(ik_bench PRIVATE
    NARROWGAP_IK_CERES_PLUGIN="$<TARGET_FILE:narrowgap_ik_ceres>"
    NARROWGAP_IK_GRADIENT_PLUGIN="$<TARGET_FILE:narrowgap_ik_gradient>")
  add_dependencies(ik_bench narrowgap_ik_ceres narrowgap_ik_gradient)
  narrowgap_project_target(ik_bench)
endif()

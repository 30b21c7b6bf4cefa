# The gradient IK benchmark, included from CMakeLists.txt: same scenarios as
# ik_ceres_bench, through the plugin's library file.
if(TARGET narrowgap_ik_gradient AND TARGET narrowgap_conformance_ik)
  add_executable(ik_gradient_bench ${CMAKE_CURRENT_LIST_DIR}/ik_gradient_bench.cpp)
  target_link_libraries(ik_gradient_bench PRIVATE narrowgap::conformance_ik benchmark::benchmark)
  target_compile_definitions(ik_gradient_bench PRIVATE
    NARROWGAP_IK_GRADIENT_PLUGIN="$<TARGET_FILE:narrowgap_ik_gradient>")
  add_dependencies(ik_gradient_bench narrowgap_ik_gradient)
  narrowgap_project_target(ik_gradient_bench)
endif()

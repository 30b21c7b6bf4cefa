# IK benchmarks (Release builds): the ceres plugin through its library file,
# on the IK conformance suite's reference manikins.
if(TARGET narrowgap_ik_ceres AND TARGET narrowgap_conformance_ik)
  add_executable(ik_ceres_bench ik_ceres_bench.cpp)
  target_link_libraries(ik_ceres_bench PRIVATE narrowgap::conformance_ik benchmark::benchmark)
  target_compile_definitions(ik_ceres_bench PRIVATE
    NARROWGAP_IK_CERES_PLUGIN="$<TARGET_FILE:narrowgap_ik_ceres>")
  add_dependencies(ik_ceres_bench narrowgap_ik_ceres)
  narrowgap_project_target(ik_ceres_bench)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/ik_gradient_bench.cmake)

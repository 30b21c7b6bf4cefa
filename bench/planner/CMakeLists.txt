# The sphere path planner on an engine-bay-like scene (the ompl plugin, loaded as the host loads it).
if(NOT TARGET narrowgap_conformance_planner OR NOT TARGET narrowgap_planner_ompl)
  return()
endif()
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE narrowgap::conformance_planner benchmark::benchmark)
target_compile_definitions(planner_bench PRIVATE
  NARROWGAP_PLANNER_OMPL_PLUGIN="$<TARGET_FILE:narrowgap_planner_ompl>")
add_dependencies(planner_bench narrowgap_planner_ompl)
narrowgap_project_target(planner_bench)

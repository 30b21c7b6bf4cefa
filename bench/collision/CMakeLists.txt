# Collision benchmarks (Release builds): the fcl and ode plugins through their library files, side by side.
if(NOT TARGET narrowgap_conformance_collision OR NOT TARGET narrowgap_collision_fcl OR NOT TARGET narrowgap_collision_ode)
  return()
endif()
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE benchmark::benchmark narrowgap::conformance_collision)
target_compile_definitions(collision_bench PRIVATE
  NARROWGAP_FCL_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_fcl>"
  NARROWGAP_ODE_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_ode>")
add_dependencies(collision_bench narrowgap_collision_fcl narrowgap_collision_ode)
narrowgap_project_target(collision_bench)

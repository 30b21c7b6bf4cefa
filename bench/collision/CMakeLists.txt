# Collision benchmarks (Release builds): the fcl plugin through its library file.
if(NOT TARGET narrowgap_conformance_collision OR NOT TARGET narrowgap_collision_fcl)
  return()
endif()
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE benchmark::benchmark narrowgap::conformance_collision)
target_compile_definitions(collision_bench PRIVATE
  NARROWGAP_FCL_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_fcl>")
add_dependencies(collision_bench narrowgap_collision_fcl)
narrowgap_project_target(collision_bench)

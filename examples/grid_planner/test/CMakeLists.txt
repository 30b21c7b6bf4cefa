include(GoogleTest)

# The planner conformance suite on the real plugin file, with this planner's tolerances.
add_executable(grid_planner_conformance_test grid_planner_conformance_test.cpp)
target_link_libraries(grid_planner_conformance_test PRIVATE narrowgap::conformance_planner GTest::gtest_main)
target_compile_definitions(grid_planner_conformance_test PRIVATE
  GRID_PLANNER_PLUGIN="$<TARGET_FILE:narrowgap_planner_grid>")
add_dependencies(grid_planner_conformance_test narrowgap_planner_grid)

# The grid planner's own behaviour: options, clearance bounds, the lattice search.
add_executable(grid_planner_test grid_planner_test.cpp)
target_link_libraries(grid_planner_test PRIVATE grid_planner_core narrowgap::conformance_planner GTest::gtest_main)

foreach(target grid_planner_conformance_test grid_planner_test)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endforeach()

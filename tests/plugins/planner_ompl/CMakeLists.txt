# Tests of the ompl planner backend: the conformance suite on the real plugin
# library, ompl-specific behaviour, and the internal pieces.
narrowgap_add_test(planner_ompl_conformance_test
  SOURCES planner_ompl_conformance_test.cpp
  LIBRARIES narrowgap::conformance_planner
  LABELS planner ompl conformance)
target_compile_definitions(planner_ompl_conformance_test PRIVATE
  NARROWGAP_PLANNER_OMPL_PLUGIN="$<TARGET_FILE:narrowgap_planner_ompl>")
add_dependencies(planner_ompl_conformance_test narrowgap_planner_ompl)

narrowgap_add_test(planner_ompl_test
  SOURCES planner_ompl_test.cpp
  LIBRARIES narrowgap::conformance_planner
  LABELS planner ompl)
target_compile_definitions(planner_ompl_test PRIVATE
  NARROWGAP_PLANNER_OMPL_PLUGIN="$<TARGET_FILE:narrowgap_planner_ompl>")
add_dependencies(planner_ompl_test narrowgap_planner_ompl)

# The internal pieces, linked directly (OMPL too, for its global RNG).
find_package(ompl REQUIRED)
narrowgap_add_test(planner_ompl_internals_test
  SOURCES planner_ompl_internals_test.cpp
  LIBRARIES narrowgap_planner_ompl_core narrowgap::conformance_planner ${OMPL_LIBRARIES}
  LABELS planner ompl)
target_include_directories(planner_ompl_internals_test SYSTEM PRIVATE "${OMPL_INCLUDE_DIR}")

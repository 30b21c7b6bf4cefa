# The `ompl` planner backend: OMPL 1.5 planners for the sphere S, then clearance smoothing.
find_package(ompl REQUIRED)

# The planner's code as a static library, so that tests can reach its parts;
# the plugin module is this plus the registration.
add_library(narrowgap_planner_ompl_core STATIC
  src/clearance_objective.cpp
  src/clearance_smoother.cpp
  src/ompl_messages.cpp
  src/ompl_planner.cpp
  src/ompl_search.cpp
  src/options.cpp
  src/path_check.cpp
  src/seeding.cpp
  src/sphere_sampler.cpp
  src/sphere_motion_validator.cpp
  src/sphere_probe.cpp)
target_include_directories(narrowgap_planner_ompl_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
# Only OMPL's own folder: its config also lists /usr/include, which must not become -isystem.
target_include_directories(narrowgap_planner_ompl_core SYSTEM PRIVATE "${OMPL_INCLUDE_DIR}")
target_link_libraries(narrowgap_planner_ompl_core PUBLIC narrowgap::interfaces PRIVATE ${OMPL_LIBRARIES})
set_target_properties(narrowgap_planner_ompl_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
narrowgap_project_target(narrowgap_planner_ompl_core)

narrowgap_add_plugin(planner_ompl
  SOURCES src/plugin.cpp
  LIBRARIES narrowgap_planner_ompl_core)

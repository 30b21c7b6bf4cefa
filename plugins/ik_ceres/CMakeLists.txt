# The `ceres` IK backend. The solver is a static library of its own so that
# the tests can reach its internals (the cost function's Jacobian); the plugin
# module adds only the registration.
find_package(Ceres QUIET)
if(NOT Ceres_FOUND)
  message(STATUS "narrowgap: Ceres not found, the ceres IK plugin is not built")
  return()
endif()

add_library(narrowgap_ik_ceres_core STATIC
  src/ceres_ik.cpp
  src/options.cpp
  src/ik_cost.cpp
  src/target_errors.cpp)
target_include_directories(narrowgap_ik_ceres_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(narrowgap_ik_ceres_core PUBLIC narrowgap::interfaces Ceres::ceres)
set_target_properties(narrowgap_ik_ceres_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
narrowgap_project_target(narrowgap_ik_ceres_core)

narrowgap_add_plugin(ik_ceres SOURCES src/plugin.cpp LIBRARIES narrowgap_ik_ceres_core)

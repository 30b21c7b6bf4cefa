# The `gradient` IK backend: damped least squares with null-space objectives,
# Eigen only. The solver is a static library so that the tests can reach its
# parts; the plugin module adds the registration.
add_library(narrowgap_ik_gradient_core STATIC
  src/center_of_mass.cpp
  src/damped_solve.cpp
  src/evaluation.cpp
  src/frame_task.cpp
  src/gradient_ik.cpp
  src/options.cpp
  src/null_space_step.cpp)
target_include_directories(narrowgap_ik_gradient_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(narrowgap_ik_gradient_core PUBLIC narrowgap::interfaces)
set_target_properties(narrowgap_ik_gradient_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
narrowgap_project_target(narrowgap_ik_gradient_core)

narrowgap_add_plugin(ik_gradient
  SOURCES src/plugin.cpp
  LIBRARIES narrowgap_ik_gradient_core)

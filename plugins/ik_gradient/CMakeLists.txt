# The `gradient` IK backend: damped least squares with null-space objectives,
# Eigen only. The solver is a static library so that the tests can reach its
# parts; the plugin module adds the registration.
add_library(narrowgap_ik_gradient_core STATIC
  center_of_mass.cpp
  damped_solve.cpp
  evaluation.cpp
  frame_task.cpp
  gradient_ik.cpp
  gradient_ik_options.cpp
  null_space_step.cpp)
target_include_directories(narrowgap_ik_gradient_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(narrowgap_ik_gradient_core PUBLIC narrowgap::framework)
set_target_properties(narrowgap_ik_gradient_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
narrowgap_project_target(narrowgap_ik_gradient_core)

narrowgap_add_plugin(ik_gradient
  SOURCES register_plugin.cpp
  LIBRARIES narrowgap_ik_gradient_core)

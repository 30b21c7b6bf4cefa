# The planner conformance suite: library narrowgap_conformance_planner (alias narrowgap::conformance_planner).
# Value-parameterised GoogleTest cases every PathPlanner backend must pass, an
# analytic collision world to run them on, and a loader of plugin factories.
if(NOT TARGET GTest::gtest)
  return()
endif()

add_library(narrowgap_conformance_planner STATIC
  src/obstacle_world.cpp
  src/planner_suite.cpp
  src/plugin_factory.cpp)
add_library(narrowgap::conformance_planner ALIAS narrowgap_conformance_planner)
target_include_directories(narrowgap_conformance_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_planner>)
target_link_libraries(narrowgap_conformance_planner PUBLIC narrowgap::interfaces GTest::gtest PRIVATE ${CMAKE_DL_LIBS})
narrowgap_project_target(narrowgap_conformance_planner)
set_target_properties(narrowgap_conformance_planner PROPERTIES EXPORT_NAME conformance_planner)
# Each suite has its own include root: a backend sees the headers of the suites it links, no others.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_planner)
install(TARGETS narrowgap_conformance_planner EXPORT narrowgapConformanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

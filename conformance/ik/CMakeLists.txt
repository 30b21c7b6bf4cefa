# The ik conformance suite: library narrowgap_conformance_ik (alias narrowgap::conformance_ik).
# A backend's test links it and adds one INSTANTIATE_IK_CONFORMANCE line (ik_suite.h).
if(NOT TARGET GTest::gtest)
  return()
endif()
add_library(narrowgap_conformance_ik STATIC
  src/analytic_world.cpp
  src/ik_cases.cpp
  src/ik_fixtures.cpp
  src/ik_suite_tests.cpp
  src/ik_test_manikin.cpp
  src/plugin_factory.cpp)
add_library(narrowgap::conformance_ik ALIAS narrowgap_conformance_ik)
target_include_directories(narrowgap_conformance_ik PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_ik>)
target_link_libraries(narrowgap_conformance_ik PUBLIC narrowgap::framework GTest::gtest PRIVATE ${CMAKE_DL_LIBS})
narrowgap_project_target(narrowgap_conformance_ik)
set_target_properties(narrowgap_conformance_ik PROPERTIES EXPORT_NAME conformance_ik)
# Each suite has its own include root: the ik and planner suites both have an analytic_world.h.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_ik)
install(TARGETS narrowgap_conformance_ik EXPORT narrowgapConformanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The ik conformance suite: library narrowgap_conformance_ik (alias narrowgap::conformance_ik).
# A backend's test links it and adds one INSTANTIATE_IK_CONFORMANCE line (ik_suite.h).
if(NOT TARGET GTest::gtest)
  return()
endif()

# The suite's reference problems without the tests (no GoogleTest): the small
# manikins, the closed-form collision world and the random cases, for a
# backend's own tests and benchmarks: narrowgap::conformance_ik_cases.
add_library(narrowgap_conformance_ik_cases STATIC
  src/analytic_world.cpp
  src/ik_cases.cpp
  src/ik_test_manikin.cpp)
add_library(narrowgap::conformance_ik_cases ALIAS narrowgap_conformance_ik_cases)
target_include_directories(narrowgap_conformance_ik_cases PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_ik>)
target_link_libraries(narrowgap_conformance_ik_cases PUBLIC narrowgap::interfaces)
narrowgap_project_target(narrowgap_conformance_ik_cases)
set_target_properties(narrowgap_conformance_ik_cases PROPERTIES EXPORT_NAME conformance_ik_cases)

add_library(narrowgap_conformance_ik STATIC
  src/ik_fixtures.cpp
  src/ik_suite_tests.cpp
  src/plugin_factory.cpp)
add_library(narrowgap::conformance_ik ALIAS narrowgap_conformance_ik)
target_link_libraries(narrowgap_conformance_ik PUBLIC narrowgap::conformance_ik_cases GTest::gtest
                      PRIVATE ${CMAKE_DL_LIBS})
narrowgap_project_target(narrowgap_conformance_ik)
set_target_properties(narrowgap_conformance_ik PROPERTIES EXPORT_NAME conformance_ik)
# Each suite has its own include root: a backend sees the headers of the suites it links, no others.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_ik)
install(TARGETS narrowgap_conformance_ik_cases narrowgap_conformance_ik EXPORT narrowgapConformanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

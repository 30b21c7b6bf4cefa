# The collision conformance suite: library narrowgap_conformance_collision (alias narrowgap::conformance_collision).
# A backend's test links it and instantiates the suite with one line (see collision_suite.h).
if(NOT TARGET GTest::gtest)
  return()
endif()
add_library(narrowgap_conformance_collision STATIC
  src/collision_reference.cpp
  src/plugin_loader.cpp
  src/collision_suite.cpp
  src/collision_suite_scene.cpp
  src/suite_cases.cpp)
add_library(narrowgap::conformance_collision ALIAS narrowgap_conformance_collision)
target_include_directories(narrowgap_conformance_collision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_collision>)
target_link_libraries(narrowgap_conformance_collision
  PUBLIC GTest::gtest narrowgap::interfaces
  PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
narrowgap_project_target(narrowgap_conformance_collision)
set_target_properties(narrowgap_conformance_collision PROPERTIES EXPORT_NAME conformance_collision)
# Each suite has its own include root: a backend sees the headers of the suites it links, no others.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/narrowgap_conformance_collision)
install(TARGETS narrowgap_conformance_collision EXPORT narrowgapConformanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

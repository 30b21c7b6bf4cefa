# The framework, in three layers, each a library and a folder; dependencies
# point down only (docs/architecture.md):
#
#   app/        narrowgap::app        study loading, plugin registry, running, compare, results,
#                                     report, and the `narrowgap` command line (app/cli/)
#   insertion/  narrowgap::insertion  the paper's algorithm: the insertion planner and its steps
#   model/      narrowgap::model      geometry, scene meshes, the manikin and its kinematics
#
# interfaces/ (narrowgap::interfaces, the plugin contract) sits between model
# and insertion: it depends on model only, and a plugin links it and nothing
# else. narrowgap::framework is every layer at once, for programs that embed
# the whole host (the tests, the fuzz targets).

# narrowgap_add_layer(<name> SOURCES ... [PUBLIC ...] [PRIVATE ...]): a shared
# library narrowgap_<name> (narrowgap::<name>) with the headers of
# <folder>/include, installed and exported.
function(narrowgap_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target narrowgap_${name})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(narrowgap::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  narrowgap_project_target(${target})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS ${target} EXPORT narrowgapTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

add_subdirectory(model)
# interfaces/ is added here, between its lower and upper layers.
add_subdirectory(${PROJECT_SOURCE_DIR}/interfaces ${PROJECT_BINARY_DIR}/interfaces)
add_subdirectory(insertion)
add_subdirectory(app)

add_library(narrowgap_framework INTERFACE)
add_library(narrowgap::framework ALIAS narrowgap_framework)
set_target_properties(narrowgap_framework PROPERTIES EXPORT_NAME framework)
target_link_libraries(narrowgap_framework INTERFACE narrowgap::app)
install(TARGETS narrowgap_framework EXPORT narrowgapTargets)

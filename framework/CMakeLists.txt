# The core library (study loading, scene, manikin, plugin host, insertion
# planner, results) and the `narrowgap` command line. Each area of src/ adds
# its own sources to the library in its CMakeLists.txt.
add_library(narrowgap_framework SHARED)
add_library(narrowgap::framework ALIAS narrowgap_framework)
set_target_properties(narrowgap_framework PROPERTIES
  OUTPUT_NAME narrowgap_framework
  EXPORT_NAME framework
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(narrowgap_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(narrowgap_framework
  PUBLIC narrowgap::interfaces
  PRIVATE yaml-cpp assimp::assimp nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(narrowgap_framework PRIVATE
  NARROWGAP_PLUGIN_BUILD_DIR="${NARROWGAP_PLUGIN_BUILD_DIR}"
  NARROWGAP_VERSION="${PROJECT_VERSION}")
narrowgap_project_target(narrowgap_framework)

add_subdirectory(src/manikin)
add_subdirectory(src/scene)
add_subdirectory(src/study)
add_subdirectory(src/plugin)
add_subdirectory(src/planner)
add_subdirectory(src/report)
add_subdirectory(app)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS narrowgap_framework EXPORT narrowgapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# narrowgap::app: everything between a study file and its result folder.
#   src/study/    reading and checking a study (YAML, --set, limits, the effective study)
#   src/manikin/  manikin files (YAML) read and written
#   src/plugin/   finding, checking and loading plugins; the registry
#   src/run/      a study's run and `compare`: set-up, the sphere path, the insertion,
#                 the result folder (result.json, benchmark.csv), interruption, progress
#   src/report/   report.html, the glTF scene, the viewer's data
#   cli/          the `narrowgap` command line
narrowgap_add_layer(app
  PUBLIC narrowgap::insertion
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(narrowgap_app PRIVATE
  NARROWGAP_PLUGIN_BUILD_DIR="${NARROWGAP_PLUGIN_BUILD_DIR}"
  NARROWGAP_VERSION="${PROJECT_VERSION}")

add_subdirectory(src/messages)
add_subdirectory(src/study)
add_subdirectory(src/manikin)
add_subdirectory(src/plugin)
add_subdirectory(src/run)
add_subdirectory(src/report)
add_subdirectory(cli)

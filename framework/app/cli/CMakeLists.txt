# The `narrowgap` command line: one file per subcommand, main.cpp only
# dispatches and maps outcomes to exit statuses.
add_executable(narrowgap
  main.cpp
  common.cpp
  cmd_run.cpp
  cmd_validate.cpp
  cmd_plugins.cpp
  cmd_compare.cpp
  cmd_batch.cpp)
target_link_libraries(narrowgap PRIVATE narrowgap::app CLI11::CLI11)
target_compile_definitions(narrowgap PRIVATE NARROWGAP_VERSION="${PROJECT_VERSION}")
set_target_properties(narrowgap PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
narrowgap_project_target(narrowgap)
install(TARGETS narrowgap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

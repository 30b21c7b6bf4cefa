# End-to-end tests of the `narrowgap` executable: exit statuses and messages.
# The fixture plugins of tests/framework/app/plugin stand in for a third-party
# plugin folder given through NARROWGAP_PLUGIN_PATH.
get_property(fixture_dirs GLOBAL PROPERTY NARROWGAP_TEST_PLUGIN_DIRS)
get_property(fixture_targets GLOBAL PROPERTY NARROWGAP_TEST_PLUGIN_TARGETS)
list(JOIN fixture_dirs ":" fixture_path)

narrowgap_add_test(cli_test
  SOURCES
    cli_process.cpp
    cli_arguments_test.cpp
    cli_study_test.cpp
    cli_plugins_test.cpp
    cli_output_test.cpp
    cli_interrupt_test.cpp
    cli_limits_test.cpp
    cli_batch_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_test PRIVATE
  NARROWGAP_CLI="$<TARGET_FILE:narrowgap>"
  NARROWGAP_TEST_PLUGIN_PATH="${fixture_path}"
  NARROWGAP_TEST_VERSION="${PROJECT_VERSION}"
  NARROWGAP_APP_LIBRARY="$<TARGET_FILE:narrowgap_app>"
  NARROWGAP_APP_SONAME="$<TARGET_SONAME_FILE_NAME:narrowgap_app>")
# $<TARGET_FILE> in a definition adds no build dependency: name them.
add_dependencies(cli_test narrowgap ${fixture_targets})

# Tests of framework/app/src/plugin: the dlopen host against small fixture
# libraries. The fixtures are built into this test folder, never into the real
# plugin folder, so `narrowgap plugins` does not list them; tests/cli points
# NARROWGAP_PLUGIN_PATH at them (see the global properties below).
set(fixture_dir "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
set(shadow_dir "${CMAKE_CURRENT_BINARY_DIR}/fixtures-shadow")

# Like narrowgap_add_plugin, but into `OUTPUT_DIRECTORY` and not installed.
# The file is named by the plugin convention, libnarrowgap_<KIND>_<NAME>.so
# (framework/app/src/plugin/plugin_file_name.h), else discovery would not look at it.
function(narrowgap_add_test_plugin target)
  cmake_parse_arguments(ARG "" "KIND;NAME;OUTPUT_DIRECTORY" "SOURCES;DEFINITIONS" ${ARGN})
  set(target narrowgap_test_${target})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE narrowgap::framework)
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "narrowgap_${ARG_KIND}_${ARG_NAME}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  narrowgap_project_target(${target})
  set_property(GLOBAL APPEND PROPERTY NARROWGAP_TEST_PLUGIN_TARGETS ${target})
endfunction()

# Valid plugins, one per kind.
narrowgap_add_test_plugin(dummy_collision KIND collision NAME dummy SOURCES fixtures/dummy_collision.cpp
  OUTPUT_DIRECTORY "${fixture_dir}")
narrowgap_add_test_plugin(dummy_ik KIND ik NAME dummy SOURCES fixtures/dummy_ik.cpp OUTPUT_DIRECTORY "${fixture_dir}")
narrowgap_add_test_plugin(dummy_planner KIND planner NAME dummy SOURCES fixtures/dummy_planner.cpp
  OUTPUT_DIRECTORY "${fixture_dir}")
# The same kind and name again, in a folder searched later: shadowed.
narrowgap_add_test_plugin(dummy_collision_again KIND collision NAME dummy SOURCES fixtures/dummy_collision.cpp
  OUTPUT_DIRECTORY "${shadow_dir}" DEFINITIONS NARROWGAP_FIXTURE_VERSION="9.9.9")
# Hand-written descriptors the host must refuse.
narrowgap_add_test_plugin(api_two KIND collision NAME api_two SOURCES fixtures/hand_written_descriptor.cpp
  OUTPUT_DIRECTORY "${fixture_dir}" DEFINITIONS NARROWGAP_FIXTURE_API_MAJOR=2 NARROWGAP_FIXTURE_NAME="api_two")
narrowgap_add_test_plugin(newer_minor KIND collision NAME newer_minor SOURCES fixtures/hand_written_descriptor.cpp
  OUTPUT_DIRECTORY "${fixture_dir}" DEFINITIONS NARROWGAP_FIXTURE_API_MINOR=99 NARROWGAP_FIXTURE_NAME="newer_minor")
narrowgap_add_test_plugin(odd_kind KIND collision NAME odd_kind SOURCES fixtures/hand_written_descriptor.cpp
  OUTPUT_DIRECTORY "${fixture_dir}" DEFINITIONS NARROWGAP_FIXTURE_KIND=7 NARROWGAP_FIXTURE_NAME="odd_kind")
narrowgap_add_test_plugin(no_factory KIND collision NAME no_factory SOURCES fixtures/hand_written_descriptor.cpp
  OUTPUT_DIRECTORY "${fixture_dir}" DEFINITIONS NARROWGAP_FIXTURE_NAME="no_factory")
# A valid collision plugin 'dummy' in a file that announces ik plugin 'mismatch'.
narrowgap_add_test_plugin(mismatch KIND ik NAME mismatch SOURCES fixtures/dummy_collision.cpp
  OUTPUT_DIRECTORY "${fixture_dir}")
# A plain shared library without the entry point, named like a plugin.
add_library(narrowgap_test_plain SHARED fixtures/plain_library.cpp)
set_target_properties(narrowgap_test_plain PROPERTIES
  OUTPUT_NAME narrowgap_collision_plain
  LIBRARY_OUTPUT_DIRECTORY "${fixture_dir}")
narrowgap_project_target(narrowgap_test_plain)
set_property(GLOBAL APPEND PROPERTY NARROWGAP_TEST_PLUGIN_TARGETS narrowgap_test_plain)
# Plugins that misbehave on request (option `fault`), one per kind, in their
# own folder: the checking wrappers must turn each fault into PluginError.
set(faulty_dir "${CMAKE_CURRENT_BINARY_DIR}/fixtures-faulty")
foreach(kind collision ik planner)
  narrowgap_add_test_plugin(faulty_${kind} KIND ${kind} NAME faulty SOURCES fixtures/faulty_${kind}.cpp
    OUTPUT_DIRECTORY "${faulty_dir}")
endforeach()
set_property(GLOBAL PROPERTY NARROWGAP_TEST_PLUGIN_DIRS "${fixture_dir}" "${shadow_dir}")

narrowgap_add_test(plugin_registry_test
  SOURCES
    discovery_test.cpp
    search_path_test.cpp
    require_test.cpp
    create_test.cpp
    file_name_test.cpp
    elf_check_test.cpp
    checked_backends_test.cpp
  LIBRARIES narrowgap::framework
  LABELS framework plugin)
target_include_directories(plugin_registry_test PRIVATE "${PROJECT_SOURCE_DIR}/framework/app/src/plugin")
target_compile_definitions(plugin_registry_test PRIVATE
  NARROWGAP_TEST_FIXTURE_DIR="${fixture_dir}"
  NARROWGAP_TEST_SHADOW_DIR="${shadow_dir}"
  NARROWGAP_TEST_FAULTY_DIR="${faulty_dir}"
  NARROWGAP_TEST_BUILD_PLUGIN_DIR="${NARROWGAP_PLUGIN_BUILD_DIR}")
get_property(fixture_targets GLOBAL PROPERTY NARROWGAP_TEST_PLUGIN_TARGETS)
add_dependencies(plugin_registry_test ${fixture_targets})

# `narrowgap run` with a fixture plugin that fails on request (a process test).
narrowgap_add_test(plugin_failure_cli_test
  SOURCES plugin_failure_cli_test.cpp
  LIBRARIES narrowgap::framework
  LABELS framework plugin cli)
target_compile_definitions(plugin_failure_cli_test PRIVATE
  NARROWGAP_TEST_CLI="$<TARGET_FILE:narrowgap>"
  NARROWGAP_TEST_FIXTURE_DIR="${fixture_dir}"
  NARROWGAP_TEST_SHADOW_DIR="${shadow_dir}"
  NARROWGAP_TEST_FAULTY_DIR="${faulty_dir}")
add_dependencies(plugin_failure_cli_test narrowgap narrowgap_runtime ${fixture_targets})

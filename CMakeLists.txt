cmake_minimum_required(VERSION 3.22)
project(narrowgap VERSION 0.1.0 DESCRIPTION "Planning a manikin's hand into narrow assembly gaps" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NARROWGAP_BUILD_TESTS "Build the test suite" ON)
option(NARROWGAP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NARROWGAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NARROWGAP_FUZZ "Build the libFuzzer targets of fuzz/ (clang; instruments every target, see scripts/fuzz)" OFF)
if(NARROWGAP_FUZZ)
  include(fuzz/instrument.cmake)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(NarrowgapWarnings)
include(NarrowgapPlugin)

# Build tree mirrors the install tree: plugins sit in <libdir>/narrowgap/plugins
# next to the framework library, which is how the host finds them in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(NARROWGAP_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/narrowgap/plugins")
set(NARROWGAP_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/${NARROWGAP_PLUGIN_INSTALL_DIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The conformance suites are GoogleTest libraries, built and installed
# whenever GoogleTest is found; the tests need it.
if(NARROWGAP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
else()
  find_package(GTest QUIET)
endif()

add_subdirectory(framework)
add_subdirectory(conformance)
add_subdirectory(plugins)
# What running a study needs and nothing more: the command line and every
# plugin, without the tests, benchmarks and conformance suites. scripts/setup
# builds only this target.
get_property(narrowgap_plugin_targets GLOBAL PROPERTY NARROWGAP_PLUGIN_TARGETS)
add_custom_target(narrowgap_runtime)
add_dependencies(narrowgap_runtime narrowgap ${narrowgap_plugin_targets})
if(NARROWGAP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(NARROWGAP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(NARROWGAP_FUZZ)
  add_subdirectory(fuzz)
endif()

# find_package(narrowgap) and narrowgap.pc for the install tree.
include(NarrowgapPackage)

# The `grid` planner: a third-party narrowgap plugin, built out of tree
# against an installed narrowgap (docs/plugins.md walks through it):
#
#   cmake -S examples/grid_planner -B build-grid -DCMAKE_PREFIX_PATH=<narrowgap prefix>
#   cmake --build build-grid && ctest --test-dir build-grid
#   NARROWGAP_PLUGIN_PATH=build-grid/lib/narrowgap/plugins narrowgap plugins
cmake_minimum_required(VERSION 3.22)
project(grid_planner VERSION 0.1.0 LANGUAGES CXX)

option(GRID_PLANNER_BUILD_TESTS "Build the conformance test (needs GoogleTest)" ON)
# Only to see the host refuse a plugin of another plugin API major version.
option(GRID_PLANNER_API_MAJOR_BUMP "Claim the next plugin API major version in the descriptor" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(GRID_PLANNER_BUILD_TESTS)
  find_package(narrowgap 0.1 REQUIRED COMPONENTS conformance)
else()
  find_package(narrowgap 0.1 REQUIRED)
endif()

# The planner as a static library, so that the tests reach its parts; the
# plugin module is this plus the registration.
add_library(grid_planner_core STATIC
  src/options.cpp
  src/grid_planner.cpp
  src/lattice_search.cpp
  src/segment_clearance.cpp)
target_include_directories(grid_planner_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(grid_planner_core PUBLIC narrowgap::interfaces)
set_target_properties(grid_planner_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# libnarrowgap_planner_grid.so in build/lib/narrowgap/plugins, installed to
# <prefix>/lib/narrowgap/plugins.
narrowgap_add_plugin(planner_grid
  SOURCES src/plugin.cpp
  LIBRARIES grid_planner_core)
if(GRID_PLANNER_API_MAJOR_BUMP)
  target_compile_definitions(narrowgap_planner_grid PRIVATE GRID_PLANNER_API_MAJOR_BUMP)
endif()

foreach(target grid_planner_core narrowgap_planner_grid)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endforeach()

if(GRID_PLANNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

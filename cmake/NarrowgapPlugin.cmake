# narrowgap_add_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...])
#
# <name> is <kind>_<plugin name>, e.g. planner_grid for the planner "grid":
# the host loads only files named libnarrowgap_<kind>_<plugin name>.so (kind
# collision, ik or planner) whose descriptor holds that kind and name.
#
# Builds the plugin library narrowgap_<name> (file libnarrowgap_<name>.so) as a
# MODULE (loaded with dlopen, never linked), with hidden visibility so that
# only the entry point is exported, into the folder where the host looks for
# plugins, and installs it there. The sources must register the plugin with
# one of the NARROWGAP_REGISTER_*_PLUGIN macros of narrowgap/plugin.h.
#
# The same file serves this repository and, installed next to
# narrowgapConfig.cmake, a third party's project after find_package(narrowgap):
#
#   build folder     NARROWGAP_PLUGIN_BUILD_DIR, default <build>/<libdir>/narrowgap/plugins
#                    (point NARROWGAP_PLUGIN_PATH at it to use the plugin uninstalled)
#   install folder   NARROWGAP_PLUGIN_INSTALL_DIR, default <libdir>/narrowgap/plugins under
#                    CMAKE_INSTALL_PREFIX: found by a narrowgap installed in the same prefix
#
# Outside this repository the plugin's run-time search path also names the
# installed narrowgap's library folder (narrowgap_LIBRARY_DIR), so that it
# loads wherever it is installed.
function(narrowgap_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "narrowgap_add_plugin(${name}): SOURCES is required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "narrowgap_add_plugin(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT name MATCHES "^(collision|ik|planner)_[A-Za-z0-9_-]+$")
    message(FATAL_ERROR "narrowgap_add_plugin(${name}): the name must be <kind>_<plugin name> with <kind> "
                        "collision, ik or planner (e.g. planner_grid); the host loads no other file")
  endif()
  include(GNUInstallDirs)
  set(install_dir "${NARROWGAP_PLUGIN_INSTALL_DIR}")
  if(NOT install_dir)
    set(install_dir "${CMAKE_INSTALL_LIBDIR}/narrowgap/plugins")
  endif()
  set(build_dir "${NARROWGAP_PLUGIN_BUILD_DIR}")
  if(NOT build_dir)
    set(build_dir "${CMAKE_BINARY_DIR}/${install_dir}")
  endif()
  # In this repository the model and interfaces libraries are two folders up; installed
  # elsewhere, it is in the narrowgap package's library folder.
  set(rpath "$ORIGIN/../..")
  if(DEFINED narrowgap_LIBRARY_DIR)
    list(APPEND rpath "${narrowgap_LIBRARY_DIR}")
  endif()

  set(target narrowgap_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE narrowgap::interfaces ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${build_dir}"
    INSTALL_RPATH "${rpath}")
  if(COMMAND narrowgap_project_target)
    narrowgap_project_target(${target})
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION "${install_dir}")
  # Every plugin of the project, for targets that depend on all of them.
  set_property(GLOBAL APPEND PROPERTY NARROWGAP_PLUGIN_TARGETS ${target})
endfunction()

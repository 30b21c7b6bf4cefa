# narrowgap_add_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...])
#
# Builds the plugin library narrowgap_<name> as a MODULE (loaded with dlopen,
# never linked), with hidden visibility so that only the entry point is
# exported, into the folder where the host looks for plugins, and installs it
# there. The sources must register the plugin with one of the
# NARROWGAP_REGISTER_*_PLUGIN macros of narrowgap/plugin.h.
function(narrowgap_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "narrowgap_add_plugin(${name}): SOURCES is required")
  endif()
  set(target narrowgap_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE narrowgap::framework ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${NARROWGAP_PLUGIN_BUILD_DIR}"
    INSTALL_RPATH "$ORIGIN/../..")
  if(COMMAND narrowgap_project_target)
    narrowgap_project_target(${target})
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION "${NARROWGAP_PLUGIN_INSTALL_DIR}")
endfunction()

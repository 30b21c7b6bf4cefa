# Installs the CMake package (find_package(narrowgap)) and the pkg-config file
# narrowgap.pc. Included once, at the end of the top-level CMakeLists.txt, after
# every installed target is defined.
include(CMakePackageConfigHelpers)

set(NARROWGAP_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/narrowgap")

# The plugin API version, read from api.h: the one place it is written.
file(STRINGS "${PROJECT_SOURCE_DIR}/interfaces/include/narrowgap/api.h" _narrowgap_api_lines
     REGEX "^#define NARROWGAP_API_VERSION_(MAJOR|MINOR) [0-9]+$")
foreach(_line IN LISTS _narrowgap_api_lines)
  string(REGEX MATCH "(MAJOR|MINOR) ([0-9]+)" _match "${_line}")
  set(NARROWGAP_API_VERSION_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()

install(EXPORT narrowgapTargets
  NAMESPACE narrowgap::
  DESTINATION "${NARROWGAP_CMAKE_INSTALL_DIR}")
if(TARGET narrowgap_conformance_planner)
  install(EXPORT narrowgapConformanceTargets
    NAMESPACE narrowgap::
    DESTINATION "${NARROWGAP_CMAKE_INSTALL_DIR}")
endif()

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/narrowgapConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/narrowgapConfig.cmake"
  INSTALL_DESTINATION "${NARROWGAP_CMAKE_INSTALL_DIR}"
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR)
# A plugin is binary-compatible within one major version (the host refuses another one).
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/narrowgapConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/narrowgapConfig.cmake"
  "${PROJECT_BINARY_DIR}/narrowgapConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/NarrowgapPlugin.cmake"
  DESTINATION "${NARROWGAP_CMAKE_INSTALL_DIR}")

# pkg-config: relocatable, the prefix found from the .pc file's own folder.
file(RELATIVE_PATH NARROWGAP_PC_PREFIX_FROM_PCFILEDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" NARROWGAP_PC_PREFIX_FROM_PCFILEDIR "${NARROWGAP_PC_PREFIX_FROM_PCFILEDIR}")
configure_file("${PROJECT_SOURCE_DIR}/cmake/narrowgap.pc.in" "${PROJECT_BINARY_DIR}/narrowgap.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/narrowgap.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")

# The shipped studies, scenes and manikins, so that an installed narrowgap runs them.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/configs/"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/narrowgap/configs"
  PATTERN "tools" EXCLUDE)

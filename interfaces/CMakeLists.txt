# The public interfaces: abstract headers, Eigen their one dependency, and
# the library libnarrowgap_interfaces.so with what every backend of an
# interface shares (src/: the collision backends' base, collision_backend.h).
file(GLOB narrowgap_interfaces_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(narrowgap_interfaces SHARED ${narrowgap_interfaces_sources})
add_library(narrowgap::interfaces ALIAS narrowgap_interfaces)
set_target_properties(narrowgap_interfaces PROPERTIES
  OUTPUT_NAME narrowgap_interfaces
  EXPORT_NAME interfaces
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(narrowgap_interfaces PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(narrowgap_interfaces PUBLIC Eigen3::Eigen)
target_compile_features(narrowgap_interfaces PUBLIC cxx_std_20)
narrowgap_project_target(narrowgap_interfaces)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS narrowgap_interfaces EXPORT narrowgapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

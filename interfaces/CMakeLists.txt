# The plugin contract: the abstract collision, IK and path planner interfaces,
# plugin options and the plugin descriptor, and the library
# libnarrowgap_interfaces.so with what every backend of an interface shares
# (src/: the collision backends' base, collision_backend.h). It depends on
# narrowgap::model (geometry, the manikin) and nothing else, and a plugin links
# it and nothing else. Added by framework/CMakeLists.txt, after model.
add_library(narrowgap_interfaces SHARED
  src/collision_backend.cpp)
add_library(narrowgap::interfaces ALIAS narrowgap_interfaces)
set_target_properties(narrowgap_interfaces PROPERTIES
  OUTPUT_NAME narrowgap_interfaces
  EXPORT_NAME interfaces
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(narrowgap_interfaces PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(narrowgap_interfaces PUBLIC narrowgap::model)
target_compile_features(narrowgap_interfaces PUBLIC cxx_std_20)
narrowgap_project_target(narrowgap_interfaces)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS narrowgap_interfaces EXPORT narrowgapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

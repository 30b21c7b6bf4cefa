# The plugin contract: the abstract collision, IK and path planner interfaces,
# plugin options and the plugin descriptor. Header only; it depends on
# narrowgap::model (geometry, the manikin) and nothing else, and a plugin links
# it and nothing else. Added by framework/CMakeLists.txt, after model.
add_library(narrowgap_interfaces INTERFACE)
add_library(narrowgap::interfaces ALIAS narrowgap_interfaces)
set_target_properties(narrowgap_interfaces PROPERTIES EXPORT_NAME interfaces)
target_include_directories(narrowgap_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(narrowgap_interfaces INTERFACE narrowgap::model)
target_compile_features(narrowgap_interfaces INTERFACE cxx_std_20)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS narrowgap_interfaces EXPORT narrowgapTargets)

# The public abstract interfaces: header only, Eigen their one dependency.
add_library(narrowgap_interfaces INTERFACE)
add_library(narrowgap::interfaces ALIAS narrowgap_interfaces)
set_target_properties(narrowgap_interfaces PROPERTIES EXPORT_NAME interfaces)
target_include_directories(narrowgap_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(narrowgap_interfaces INTERFACE Eigen3::Eigen)
target_compile_features(narrowgap_interfaces INTERFACE cxx_std_20)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS narrowgap_interfaces EXPORT narrowgapTargets)

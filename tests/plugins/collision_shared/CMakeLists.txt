# What the fcl and ode backends' tests share (backend_cases.h): a static
# library both test executables link.
add_library(collision_backend_cases STATIC backend_cases.cpp)
target_include_directories(collision_backend_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(collision_backend_cases PUBLIC narrowgap::conformance_collision)
narrowgap_project_target(collision_backend_cases)

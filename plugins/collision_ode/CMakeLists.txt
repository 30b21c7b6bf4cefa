# The ode collision backend (ODE 0.16, Debian's libode-dev): plugin library narrowgap_collision_ode.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
narrowgap_add_plugin(collision_ode
  SOURCES
    src/ode_runtime.cpp
    src/ode_mesh.cpp
    src/ode_world.cpp
    src/ode_plugin.cpp
  LIBRARIES PkgConfig::ODE)

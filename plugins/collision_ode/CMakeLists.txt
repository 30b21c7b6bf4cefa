# The ode collision backend (ODE 0.16, Debian's libode-dev): plugin library narrowgap_collision_ode.
# The checks and query loops are narrowgap::interfaces' CollisionBackend; src/ holds the geometry.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
narrowgap_add_plugin(collision_ode
  SOURCES
    src/options.cpp
    src/ode_runtime.cpp
    src/mesh_tree.cpp
    src/ode_mesh.cpp
    src/ode_contacts.cpp
    src/ode_world.cpp
    src/ode_distances.cpp
    src/plugin.cpp
  LIBRARIES PkgConfig::ODE)

# Tests of this backend: the collision conformance suite and ODE-specific
# cases, all through the real plugin library, and the fcl-versus-ode
# agreement on the default manikin in a shipped scene.
narrowgap_add_test(collision_ode_test
  SOURCES
    ode_conformance_test.cpp
    ode_backend_test.cpp
  LIBRARIES narrowgap::conformance_collision Threads::Threads
  LABELS plugin collision)
target_compile_definitions(collision_ode_test PRIVATE
  NARROWGAP_ODE_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_ode>")
add_dependencies(collision_ode_test narrowgap_collision_ode)

# Tests of this backend: the collision conformance suite and ODE-specific
# cases, all through the real plugin library, and the fcl-versus-ode
# agreement on the default manikin in a shipped scene.
narrowgap_add_test(collision_ode_test
  SOURCES
    ode_conformance_test.cpp
    ode_backend_test.cpp
  LIBRARIES collision_backend_cases Threads::Threads
  LABELS plugin collision)
target_compile_definitions(collision_ode_test PRIVATE
  NARROWGAP_ODE_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_ode>")
add_dependencies(collision_ode_test narrowgap_collision_ode)

# The plugin's own mesh tree, compiled in (it is internal to the plugin).
narrowgap_add_test(collision_ode_mesh_tree_test
  SOURCES
    mesh_tree_test.cpp
    ${PROJECT_SOURCE_DIR}/plugins/collision_ode/src/mesh_tree.cpp
  LIBRARIES narrowgap::conformance_collision
  LABELS plugin collision)
target_include_directories(collision_ode_mesh_tree_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/collision_ode/src)

# fcl and ode on the default manikin in the engine bay (both plugin files).
narrowgap_add_test(collision_fcl_ode_agreement_test
  SOURCES fcl_ode_agreement_test.cpp
  LIBRARIES narrowgap::conformance_collision narrowgap::framework
  LABELS integration collision)
target_compile_definitions(collision_fcl_ode_agreement_test PRIVATE
  NARROWGAP_FCL_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_fcl>"
  NARROWGAP_ODE_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_ode>")
add_dependencies(collision_fcl_ode_agreement_test narrowgap_collision_fcl narrowgap_collision_ode)

# Tests of this backend: the collision conformance suite and FCL-specific cases,
# all through the real plugin library.
narrowgap_add_test(collision_fcl_test
  SOURCES
    fcl_conformance_test.cpp
    fcl_backend_test.cpp
    fcl_cache_test.cpp
  LIBRARIES collision_backend_cases
  LABELS plugin collision)
target_compile_definitions(collision_fcl_test PRIVATE
  NARROWGAP_FCL_PLUGIN_FILE="$<TARGET_FILE:narrowgap_collision_fcl>")
add_dependencies(collision_fcl_test narrowgap_collision_fcl)

# The plugin's own tree builder and mesh queries, compiled in (they are
# internal to the plugin).
narrowgap_add_test(collision_fcl_rss_tree_test
  SOURCES
    rss_tree_test.cpp
    mesh_obstacle_test.cpp
    ${PROJECT_SOURCE_DIR}/plugins/collision_fcl/src/rss_tree.cpp
    ${PROJECT_SOURCE_DIR}/plugins/collision_fcl/src/mesh_obstacle.cpp
    ${PROJECT_SOURCE_DIR}/plugins/collision_fcl/src/closest_points.cpp
  LIBRARIES narrowgap::conformance_collision fcl
  LABELS plugin collision)
target_include_directories(collision_fcl_rss_tree_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/collision_fcl/src)

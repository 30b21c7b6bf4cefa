# The fcl collision backend (FCL 0.7 with libccd): plugin library narrowgap_collision_fcl.
# The checks and query loops are narrowgap::interfaces' CollisionBackend; src/ holds the geometry.
find_package(fcl REQUIRED)
narrowgap_add_plugin(collision_fcl
  SOURCES
    src/options.cpp
    src/closest_points.cpp
    src/rss_tree.cpp
    src/mesh_obstacle.cpp
    src/bvh_cache.cpp
    src/obstacle_tree.cpp
    src/fcl_model.cpp
    src/fcl_world.cpp
    src/fcl_box.cpp
    src/fcl_self.cpp
    src/plugin.cpp
  LIBRARIES fcl)

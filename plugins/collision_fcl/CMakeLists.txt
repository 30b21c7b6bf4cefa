# The fcl collision backend (FCL 0.7 with libccd): plugin library narrowgap_collision_fcl.
find_package(fcl REQUIRED)
narrowgap_add_plugin(collision_fcl
  SOURCES
    src/closest_points.cpp
    src/mesh_obstacle.cpp
    src/obstacle_tree.cpp
    src/fcl_world.cpp
    src/fcl_plugin.cpp
  LIBRARIES fcl)

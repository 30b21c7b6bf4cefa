target_sources(narrowgap_framework PRIVATE
  mesh_io.cpp
  point_inside.cpp
  rpy.cpp
  shape_bounds.cpp
  workspace.cpp)

target_sources(narrowgap_framework PRIVATE
  mesh_io.cpp
  mesh_readers.cpp
  point_inside.cpp
  rpy.cpp
  shape_bounds.cpp
  workspace.cpp)

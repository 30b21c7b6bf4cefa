target_sources(narrowgap_framework PRIVATE
  mesh_io.cpp
  mesh_text.cpp
  obj_reader.cpp
  ply_reader.cpp
  stl_reader.cpp
  point_inside.cpp
  rpy.cpp
  shape_bounds.cpp
  workspace.cpp)

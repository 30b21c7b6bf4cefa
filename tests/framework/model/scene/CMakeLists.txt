# Tests of framework/model/src/scene: the mesh readers, bounds, point-in-mesh.
narrowgap_add_test(scene_mesh_io_test SOURCES mesh_io_test.cpp mesh_limits_test.cpp LIBRARIES narrowgap::framework LABELS scene)
narrowgap_add_test(scene_bounds_test SOURCES shape_bounds_test.cpp workspace_test.cpp rpy_test.cpp
  LIBRARIES narrowgap::framework LABELS scene)
narrowgap_add_test(scene_point_inside_test SOURCES point_inside_test.cpp LIBRARIES narrowgap::framework LABELS scene)

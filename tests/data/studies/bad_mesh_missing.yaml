study: bad_mesh_missing
scene:
  obstacles:
    - name: bay
      shape: mesh
      file: ../meshes/no_such_mesh.stl
task:
  goal: [600, 0, 1000]

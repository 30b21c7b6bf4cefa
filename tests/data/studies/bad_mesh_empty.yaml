study: bad_mesh_empty
scene:
  obstacles:
    - name: bay
      shape: mesh
      file: ../meshes/empty.stl
task:
  goal: [600, 0, 1000]

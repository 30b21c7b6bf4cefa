study: bad_mesh_corrupt
scene:
  obstacles:
    - name: bay
      shape: mesh
      file: ../meshes/corrupt.stl
task:
  goal: [600, 0, 1000]

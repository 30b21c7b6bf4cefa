# Two pipes and a bracket mesh; the mesh path is relative to this file.
description: two pipes and a bracket
obstacles:
  - name: lower_pipe
    shape: cylinder
    radius: 20
    length: 600
    pose: {position: [600, 0, 950], rpy: [0, 90, 0]}
  - name: upper_pipe
    shape: cylinder
    radius: 20
    length: 600
    pose: {position: [600, 0, 1002], rpy: [0, 90, 0]}
  - name: bracket
    shape: mesh
    file: ../meshes/cube_two_objects.obj
    pose: {position: [700, 0, 1100]}

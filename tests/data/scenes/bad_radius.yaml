# A scene file with an error: its message must name this file and line.
obstacles:
  - name: lower_pipe
    shape: cylinder
    radius: -5
    length: 600

# One box, for --set scene.file=...
obstacles:
  - name: small_box
    shape: box
    size: [10, 10, 10]

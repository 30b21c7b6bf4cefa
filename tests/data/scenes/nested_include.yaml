# Scene files do not include other scene files.
file: pipes.yaml

# Tests of framework/src/scene.

# Tests of framework/src/plugin.

# Tests of framework/src/planner.

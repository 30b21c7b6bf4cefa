# Tests of framework/src/study.

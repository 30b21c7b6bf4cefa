# Tests of framework/src/manikin.

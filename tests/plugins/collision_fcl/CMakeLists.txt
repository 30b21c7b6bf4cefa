# Tests of this backend.

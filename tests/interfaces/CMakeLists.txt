# Tests of the interfaces library: CollisionBackend on a fake backend.
narrowgap_add_test(collision_backend_test
  SOURCES collision_backend_test.cpp
  LIBRARIES narrowgap::interfaces
  LABELS collision)

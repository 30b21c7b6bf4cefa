# Conformance suites, one per interface, shipped so that third-party plugin
# authors run them against their own backends with one instantiation line.
# Each is a static library of GoogleTest tests: narrowgap::conformance_<kind>.
add_subdirectory(collision)
add_subdirectory(ik)
add_subdirectory(planner)

# The test tree mirrors the code it tests.
include(NarrowgapTesting)
add_subdirectory(interfaces)
add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(cli)
add_subdirectory(studies)

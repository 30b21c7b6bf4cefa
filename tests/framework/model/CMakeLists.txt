add_subdirectory(manikin)
add_subdirectory(scene)

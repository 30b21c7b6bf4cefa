# One folder per layer of framework/, as the code (docs/architecture.md).
add_subdirectory(model)
add_subdirectory(insertion)
add_subdirectory(app)

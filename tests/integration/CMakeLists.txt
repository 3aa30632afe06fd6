# tests for tests/integration
add_subdirectory(launch)
add_subdirectory(dds)

# tests for tests/integration
add_subdirectory(launch)

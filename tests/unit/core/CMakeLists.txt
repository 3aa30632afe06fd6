# tests for tests/unit/core
add_subdirectory(interval)

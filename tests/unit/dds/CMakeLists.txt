# tests for tests/unit/dds
add_subdirectory(transport)
add_subdirectory(messages)

# tests for tests/unit/core
add_subdirectory(interval)
add_subdirectory(tracking)
add_subdirectory(plant)
add_subdirectory(ode)
add_subdirectory(model)
add_subdirectory(planning)
add_subdirectory(map)

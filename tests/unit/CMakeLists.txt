add_subdirectory(core)
add_subdirectory(dds)
add_subdirectory(config)
add_subdirectory(launch)

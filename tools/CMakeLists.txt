add_subdirectory(bench)
add_subdirectory(launch)
add_subdirectory(figure)
add_subdirectory(dds_probe)

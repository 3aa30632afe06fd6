add_subdirectory(bench)
add_subdirectory(launch)
add_subdirectory(figure)
add_subdirectory(dds_probe)
if(TARGET vtt::plant_node AND TARGET vtt::figure)
  add_subdirectory(demo_monitor)  # vtt_demo: the main demo's driver, summary and Figure 6
endif()
add_subdirectory(ros)
add_subdirectory(bag)

# Fast DDS type support: plain message structs <-> fastddsgen classes, and CDR helpers.
# Link it PRIVATE from the Fast DDS backend: it carries the generated include directory, which
# must never meet the Cyclone one (both generators write the same header paths).
vtt_add_library(dds_fastdds_types
  SOURCES
    builtin_interfaces.cpp
    std_msgs.cpp
    geometry_msgs.cpp
    nav_msgs.cpp
    sensor_msgs.cpp
    visualization_msgs.cpp
    diagnostic_msgs.cpp
    rcl_interfaces.cpp
    rmw_dds_common.cpp
    vtt_msgs.cpp
    type_support.cpp
    cdr.cpp
  PUBLIC_LIBS vtt::messages vtt::msgs_fastdds)

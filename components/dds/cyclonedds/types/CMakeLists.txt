# Cyclone DDS type support: plain message structs <-> idlc C structs (conversions generated from
# the .msg files), and CDR helpers.
# Link it PRIVATE from the Cyclone backend: it carries the generated include directory, which
# must never meet the Fast DDS one (both generators write the same header paths).
vtt_generate_message_code(BACKEND cyclonedds TARGET vtt_dds_cyclonedds_types_generated
  OUT_DIR generated_dir OUT_SOURCE generated_source)
vtt_add_library(dds_cyclonedds_types
  SOURCES
    ${generated_source}
    cdr.cpp
  PUBLIC_LIBS vtt::messages vtt::msgs_cyclonedds)
add_dependencies(vtt_dds_cyclonedds_types vtt_dds_cyclonedds_types_generated)
target_include_directories(vtt_dds_cyclonedds_types PUBLIC $<BUILD_INTERFACE:${generated_dir}>)

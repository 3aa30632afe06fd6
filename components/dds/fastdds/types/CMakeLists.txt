# Fast DDS type support: plain message structs <-> fastddsgen classes (conversions generated from
# the .msg files), and CDR helpers.
# Link it PRIVATE from the Fast DDS backend: it carries the generated include directory, which
# must never meet the Cyclone one (both generators write the same header paths).
vtt_generate_message_code(BACKEND fastdds TARGET vtt_dds_fastdds_types_generated
  OUT_DIR generated_dir OUT_SOURCE generated_source)
vtt_add_library(dds_fastdds_types
  SOURCES
    ${generated_source}
    cdr.cpp
  PUBLIC_LIBS vtt::messages vtt::msgs_fastdds)
add_dependencies(vtt_dds_fastdds_types vtt_dds_fastdds_types_generated)
target_include_directories(vtt_dds_fastdds_types PUBLIC $<BUILD_INTERFACE:${generated_dir}>)
